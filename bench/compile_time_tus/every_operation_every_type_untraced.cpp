// Compile-time probe (bench/compile_time): every_operation_every_type.cpp with each sandwich
// computed as two eager products instead of a traced rga::fuse kernel (issue 5's bound: tracing
// may make the every-operation TU at most 1.5 times slower to compile).
#define RGA_PROBE_UNTRACED 1
#include "every_operation_every_type.cpp"
