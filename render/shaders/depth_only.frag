// Depth prepass: depth is all it writes (the fixed-function depth test does the work).
void main() {}
