#version 460
// Pick pass, fragment stage: the face's object index (0xffffff: the ground).
layout(location = 0) flat in uint inObject;
layout(location = 0) out uint outObject;

void main() { outObject = inObject; }
