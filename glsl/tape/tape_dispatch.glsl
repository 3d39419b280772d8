// How a step picks its operation (docs/tape.md has what each costs on llvmpipe), chosen by
// HF_TAPE_DISPATCH: 0 a switch, 1 one if-chain, 2 if-chains grouped by operand count. A step's
// body is written once between HF_TAPE_BEGIN and HF_TAPE_END: HF_TAPE_GROUP(o) opens the group
// of the operations below op code o (after the previous group's), HF_TAPE_CASE(o) one operation.
// The macros open and close braces, so a case is plain statements and needs no break.

#if HF_TAPE_DISPATCH == 0
#define HF_TAPE_BEGIN switch (op) { default:
#define HF_TAPE_GROUP(o)
#define HF_TAPE_CASE(o) break; case o:
#define HF_TAPE_END break; }
#elif HF_TAPE_DISPATCH == 1
#define HF_TAPE_BEGIN if (false) {
#define HF_TAPE_GROUP(o)
#define HF_TAPE_CASE(o) } else if (op == o) {
#define HF_TAPE_END }
#else
#define HF_TAPE_BEGIN if (false) { if (false) {
#define HF_TAPE_GROUP(o) } } else if (op < o) { if (false) {
#define HF_TAPE_CASE(o) } else if (op == o) {
#define HF_TAPE_END } }
#endif
