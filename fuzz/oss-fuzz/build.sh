#!/bin/bash -eu
# fuzz/oss-fuzz/build.sh -- OSS-Fuzz / ClusterFuzzLite build script.
# Follows the convention: compilers and flags come from $CC $CFLAGS (the
# engine's sanitizer and coverage flags), the engine from
# $LIB_FUZZING_ENGINE, binaries and their seed corpora/options/dictionaries
# go to $OUT. Run from the repository root ($SRC/skidproof). The same
# fuzz/NAME/NAME.c harnesses are used unchanged by `make fuzz`.
# Local try-out: CC=clang-19 CFLAGS="-fsanitize=fuzzer-no-link,address,undefined" \
#   LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=/tmp/out fuzz/oss-fuzz/build.sh
cd "$(dirname "$0")/../.."
: "${CC:=clang}" "${CFLAGS:=}" "${LIB_FUZZING_ENGINE:=-fsanitize=fuzzer}" "${OUT:=build/oss-fuzz}"
mkdir -p "$OUT/obj"
OUT=$(cd "$OUT" && pwd)
INC="-D_POSIX_C_SOURCE=200809L -Isrc/controller -Isrc/plant -Isrc/sim -Isrc/io"
objs=()
for src in src/controller/*.c src/plant/*.c src/sim/*.c src/io/*.c; do
    obj="$OUT/obj/$(echo "$src" | tr / _ | sed 's/\.c$/.o/')"
    # shellcheck disable=SC2086
    $CC $CFLAGS -std=c11 $INC -c "$src" -o "$obj"
    objs+=("$obj")
done
ar rcs "$OUT/obj/libskidproof.a" "${objs[@]}"
for dir in fuzz/*/; do
    name=$(basename "$dir")
    [ -f "fuzz/$name/$name.c" ] || continue
    # shellcheck disable=SC2086
    $CC $CFLAGS -std=c11 $INC "fuzz/$name/$name.c" -o "$OUT/$name" \
        $LIB_FUZZING_ENGINE "$OUT/obj/libskidproof.a" -linih -lm -ldl
    if [ -d "fuzz/corpus/$name" ]; then
        (cd "fuzz/corpus/$name" && zip -q -r "$OUT/${name}_seed_corpus.zip" . ) || true
    fi
    # if, not &&: a harness without a dictionary must not fail the build
    if [ -f "fuzz/$name/$name.options" ]; then cp "fuzz/$name/$name.options" "$OUT/"; fi
    if [ -f "fuzz/dict/$name.dict" ]; then cp "fuzz/dict/$name.dict" "$OUT/"; fi
done
