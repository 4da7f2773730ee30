# mk/proof-hil.mk -- WP proof of the wire-protocol decoder (src/io/hil_codec.c),
# the one piece of the unit's side that parses untrusted bytes: no runtime
# error for any input bytes and any length (-wp-rte), and every decoded field
# exactly the little-endian value of its bytes (the contracts in hil_codec.h).
#   make proof-hil          prove (prover runs, refreshes proofs/cache/hil)
#   make proof-replay-hil   replay from the cache only
# In the gate (PROOF_MODULES): make proof-replay, hence make check, replays
# it from the committed cache proofs/cache/hil. What is proved and what is
# not: docs/protocol.md "Proof".
PROOF_hil_SRCS   := src/io/hil_codec.c
PROOF_hil_FLAGS  := -cpp-extra-args="-Isrc/io -Isrc/controller"
PROOF_hil_COMMON  = $(WP_COMMON)
# a cache key is one prover's task, whatever -wp-par: update may run two
PROOF_hil_update_SCHED  := -wp-prover cvc4,z3,cvc5 -wp-par 2
# the replay without cvc5, as the controller's (mk/proof.mk): it proves no
# goal of the decoder
PROOF_hil_offline_SCHED := -wp-prover cvc4,z3 -wp-par 1
PROOF_hil_PARTS  := all
PROOF_hil_all_FLAGS :=
PROOF_hil_GATE      := tools/proof_report_module
PROOF_hil_GATE_ARGS := "IEEE float (default) / integers"
PROOF_SPLIT_MODULES += hil
PROOF_MODULES += hil
