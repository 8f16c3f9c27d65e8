// The tone pass's pipeline variants (render/tone_pass.hpp): which of its
// optional features a variant's code holds. false compiles the feature out
// (lavapipe runs a branch on a storage-buffer value as code, taken or not);
// true (the general shader) leaves it to the frame's uniforms, as before.
// The pass builds a variant per set of features a frame's style uses.
layout(constant_id = 0) const bool kShadowMapCode = true;    // frame.shadowCascades > 0
layout(constant_id = 1) const bool kWindowCode = true;       // frame.windowsEnabled
layout(constant_id = 2) const bool kFogCode = true;          // frame.fogStrength > 0
layout(constant_id = 3) const bool kHintCode = true;         // frame.hintStrength > 0
layout(constant_id = 4) const bool kHeightScaleCode = true;  // frame.heightScaled
