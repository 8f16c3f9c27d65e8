// Sanitizer builds keep every shared library the Vulkan loader opens (the
// driver, the validation layer, LLVM) mapped until the process ends, so that
// LeakSanitizer can name the library a leak comes from and the suppressions
// (tests/sanitizers/lsan.supp) can list those third-party libraries by name.
// Without it the loader's dlclose leaves "<unknown module>" frames that no
// suppression can match. A no-op in normal builds.
#pragma once

namespace vedute::vk {

// Called by Context's constructor; it is what links the override in.
void keepLoadedModules();

}  // namespace vedute::vk
