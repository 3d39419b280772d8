// How a step picks its operation, chosen by HF_TAPE_DISPATCH: 0 a switch, 1 an if-chain (on
// llvmpipe both cost the same: docs/tape.md). A step's body is written once between
// HF_TAPE_BEGIN and HF_TAPE_END, HF_TAPE_CASE(o) before each operation's statements; the macros
// open and close the braces, so a case needs no break. The cases of the optional groups
// (HF_TAPE_LOGIC, HF_TAPE_ROUNDING, HF_TAPE_EXPONENTIAL, HF_TAPE_TRIGONOMETRY: 0 or 1) are
// compiled only where their group is on: llvmpipe runs every compiled case at every step.

#if HF_TAPE_DISPATCH == 0
#define HF_TAPE_BEGIN switch (op) { default:
#define HF_TAPE_CASE(o) break; case o:
#define HF_TAPE_END break; }
#else
#define HF_TAPE_BEGIN if (false) {
#define HF_TAPE_CASE(o) } else if (op == o) {
#define HF_TAPE_END }
#endif
