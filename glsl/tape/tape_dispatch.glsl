// How a step picks its operation, chosen by HF_TAPE_DISPATCH: 0 a switch, 1 an if-chain (on
// llvmpipe both cost the same: docs/tape.md). A step's body is written once between
// HF_TAPE_BEGIN and HF_TAPE_END, HF_TAPE_CASE(o) before each operation's statements; the macros
// open and close the braces, so a case needs no break. The case lists themselves
// (HF_TAPE_POINT_CASES, HF_TAPE_INTERVAL_CASES) are defined by hf::tape::interpreter_glsl from
// the table of hf2glsl/tape/interpreter_ops.cpp, with the cases of the optional groups the
// interpreter was made with only: llvmpipe runs every compiled case at every step.

#if HF_TAPE_DISPATCH == 0
#define HF_TAPE_BEGIN switch (op) { default:
#define HF_TAPE_CASE(o) break; case o:
#define HF_TAPE_END break; }
#else
#define HF_TAPE_BEGIN if (false) {
#define HF_TAPE_CASE(o) } else if (op == o) {
#define HF_TAPE_END }
#endif
