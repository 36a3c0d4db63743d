// Stencil resolve of one shadowed light: its bit, ORed (GL_COLOR_LOGIC_OP) into the shadow mask layer where
// the stencil count is not zero.
layout(location = 0) uniform uint uBit;
layout(location = 0) out uint outMask;

void main() { outMask = uBit; }
