#!/bin/sh
# proof_versions.sh [JSON_OUT] -- installed vs pinned (tools/versions.env)
# versions of the proof tools; prints a table, optionally writes JSON.
# Exit 0 always: a mismatch is reported (the merged report shows it), the
# proofs themselves gate on their results.
set -u
. "$(dirname "$0")/versions.env"
first() { sed -n 1p; }
framac=$(frama-c -version 2>/dev/null | first | sed 's/^\([0-9.]*\).*/\1/')
why3=$(why3 --version 2>/dev/null | first | sed 's/.*version \([0-9.]*\).*/\1/')
z3=$(z3 --version 2>/dev/null | first | sed 's/.*version \([0-9.]*\).*/\1/')
cvc4=$(cvc4 --version 2>/dev/null | first | sed 's/.*version \([0-9.]*\).*/\1/')
cvc5=$(cvc5 --version 2>/dev/null | first | sed 's/.*version \([0-9.]*\).*/\1/')
gappa=$(gappa --version 2>&1 | first | sed 's/Gappa \([0-9.]*\).*/\1/')
ocaml=$(ocamlopt -version 2>/dev/null | first)
rows="frama-c $PIN_FRAMAC $framac
why3 $PIN_WHY3 $why3
z3 $PIN_Z3 $z3
cvc4 $PIN_CVC4 $cvc4
cvc5 $PIN_CVC5 $cvc5
gappa $PIN_GAPPA $gappa
ocaml $PIN_OCAML $ocaml"
printf '%-8s %-10s %-10s %s\n' tool pinned installed match
echo "$rows" | while read -r t p i; do
    case "$i" in "$p"*) m=yes ;; *) m=NO ;; esac
    printf '%-8s %-10s %-10s %s\n' "$t" "$p" "${i:-absent}" "$m"
done
if [ $# -ge 1 ]; then
    echo "$rows" | awk 'BEGIN { printf "[" } { if (NR > 1) printf ","; m = (index($3, $2) == 1) ? "true" : "false";
        printf "{\"tool\":\"%s\",\"pinned\":\"%s\",\"installed\":\"%s\",\"match\":%s}", $1, $2, $3, m }
        END { print "]" }' > "$1"
fi
