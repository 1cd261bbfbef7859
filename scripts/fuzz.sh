#!/usr/bin/env bash
# Fuzzes the NASTRAN reader with libFuzzer (clang, ASan + UBSan) for a bounded time.
#   bash scripts/fuzz.sh [SECONDS=60] [OUT_DIR=build-fuzz]
# Builds fuzz/nastran_reader_fuzz.cpp with the reader's own sources (every line instrumented),
# seeds it with tests/nastran_corpus, and fails (exit 1) on a crash, a leak, undefined behaviour
# or a hang (> 10 s for one input); the offending input is left in OUT_DIR (crash-*, timeout-*)
# and belongs in tests/nastran_corpus/fuzz/ once fixed. Installs clang and libclang-rt-14-dev
# when missing (Debian), as CI does.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
seconds=${1:-60}
out=${2:-build-fuzz}
need=()
command -v clang++ >/dev/null || need+=(clang)
compgen -G "/usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null || need+=(libclang-rt-14-dev)
if [ ${#need[@]} -gt 0 ]; then
  echo "fuzz: installing ${need[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q </dev/null
  $SUDO apt-get install -y -q --no-install-recommends "${need[@]}" </dev/null
fi
mkdir -p "$out/corpus"
sources=(fuzz/nastran_reader_fuzz.cpp src/io/nastran/lexer.cpp src/io/nastran/value.cpp src/io/nastran/control.cpp
         src/io/nastran/bulk_reader.cpp src/io/nastran/bulk_data.cpp src/io/nastran/reader.cpp
         src/io/detail/suggest.cpp src/core/error.cpp src/core/text.cpp)
echo "fuzz: building $out/nastran_reader_fuzz"
clang++ -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=undefined -Iinclude -Isrc "${sources[@]}" -o "$out/nastran_reader_fuzz"
echo "fuzz: running for ${seconds} s (seed corpus tests/nastran_corpus)"
cd "$out"
./nastran_reader_fuzz -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 corpus "$repo/tests/nastran_corpus" 2>&1 | tail -25
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ]; then
  echo "fuzz: FAILED (exit $status); see $out/crash-* / timeout-* / leak-*" >&2
  exit 1
fi
echo "fuzz: no crash in ${seconds} s"
