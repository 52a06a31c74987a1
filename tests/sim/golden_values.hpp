#pragma once
// Golden results of the reference runs in determinism_test.cpp (21x21 square, seed 42).
// Re-record only for a deliberate change of simulated behaviour, and say so in the commit.
#define GOLDEN_C1_STEPS 10792
#define GOLDEN_C1_HASH 7282230975531485078ULL
#define GOLDEN_C30_STEPS 601
#define GOLDEN_C30_HASH 5049627508773438551ULL
#define GOLDEN_I10_STEPS 1047
#define GOLDEN_I10_HASH 11858205099933339588ULL
