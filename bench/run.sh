#!/usr/bin/env bash
# Runs the brace benchmarks and regenerates bench/RESULTS.md.
#   bash bench/run.sh BUILD_DIR [--with-dense-1000] [--with-study]
# BUILD_DIR: a Release build tree (cmake -S . -B BUILD_DIR -G Ninja -DCMAKE_BUILD_TYPE=Release).
# The two benchmark targets are (re)built first. Results: BUILD_DIR/bench-*.json.
# The default run takes a few minutes on 2 cores (about 3 of them the design studies below), and
# also builds brace (the app the study benchmarks run). --with-dense-1000 adds the dense
# eigensolve of the 1,000-node frame (5,850 DOFs, one run, several minutes) so that RESULTS.md
# carries the Spectra/dense ratio at that size. The design-study benchmarks (bench/bench_study.sh:
# whole `brace study` runs) always run; --with-study adds the 1,000-point junction
# sweep on 1 and 2 threads and 2 MPI ranks and the reuse on / off runs (about half an hour).
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: bash bench/run.sh BUILD_DIR [--with-dense-1000] [--with-study]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
dense_1000=0
with_study=0
for a in "${@:2}"; do
  case "$a" in
    --with-dense-1000) dense_1000=1 ;;
    --with-study) with_study=1 ;;
    *) echo "run.sh: unknown option '$a'" >&2; exit 2 ;;
  esac
done
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

build_type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")
if [[ "$build_type" != "Release" ]]; then
  echo "run.sh: $build is a '$build_type' build; benchmark a Release build" >&2
  exit 2
fi
if ! cmake --build "$build" --target bench_beam_element bench_modes bench_vlm bench_dlm bench_flutter bench_nastran_reader bench_shell bench_detailed_box brace; then
  echo "run.sh: building the benchmarks failed (if the tree is mid-edit, retry in a minute)" >&2
  exit 1
fi

rm -f "$build"/bench-*.json "$build"/bench-meta.txt
# The commit and the state of the measured sources at the start of the run.
repo=$(cd "$here/.." && pwd)
{
  echo "commit=$(git -C "$repo" rev-parse --short=12 HEAD 2>/dev/null || echo '?')"
  echo "subject=$(git -C "$repo" log -1 --format=%s 2>/dev/null || true)"
  echo "modified=$(git -C "$repo" status --porcelain -- src include bench 2>/dev/null | wc -l)"
  echo "started=$(date -u +%Y-%m-%dT%H:%M:%SZ)"
} > "$build/bench-meta.txt"
common=(--benchmark_min_time=0.2 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
        --benchmark_format=json)
echo "run.sh: element benchmarks" >&2
"$build/bench/bench_beam_element" "${common[@]}" \
  > "$build/bench-beam_element.json"
echo "run.sh: modes benchmarks" >&2
"$build/bench/bench_modes" "${common[@]}" --benchmark_filter='-^eigensolve/grid1000/dense' \
  > "$build/bench-modes.json"
echo "run.sh: vortex-lattice benchmarks" >&2
"$build/bench/bench_vlm" --benchmark_min_time=0.1 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$build/bench-vlm.json"
echo "run.sh: doublet-lattice benchmarks (about two minutes)" >&2
"$build/bench/bench_dlm" --benchmark_min_time=0.1 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_filter='-BM_DlmScaling' --benchmark_format=json > "$build/bench-dlm.json"
echo "run.sh: doublet-lattice scaling to 4,000 panels, 1 and 2 threads (one run each, about two minutes)" >&2
"$build/bench/bench_dlm" --benchmark_filter='BM_DlmScaling' --benchmark_format=json > "$build/bench-dlm-scaling.json"
echo "run.sh: flutter benchmarks" >&2
"$build/bench/bench_flutter" --benchmark_min_time=0.2 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$build/bench-flutter.json"
echo "run.sh: NASTRAN reader and deck run" >&2
"$build/bench/bench_nastran_reader" --benchmark_min_time=0.2 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$build/bench-nastran.json"
echo "run.sh: shell benchmarks" >&2
"$build/bench/bench_shell" --benchmark_min_time=0.1 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$build/bench-shell.json"
echo "run.sh: the detailed strut-braced wing box" >&2
"$build/bench/bench_detailed_box" --benchmark_min_time=0.1 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_format=json > "$build/bench-detailed-box.json"
if [[ $dense_1000 == 1 ]]; then
  echo "run.sh: dense eigensolve of the 1,000-node frame (minutes)" >&2
  "$build/bench/bench_modes" --benchmark_format=json --benchmark_filter='^eigensolve/grid1000/dense' \
    > "$build/bench-modes-dense1000.json"
fi
echo "run.sh: brace run, the reference chain (3 times)" >&2
rm -rf "$build"/bench-sbw-run-*
for i in 1 2 3; do
  /usr/bin/time -f "%e %U %S" -o "$build/bench-sbw-run-$i.time" "$build/apps/brace/brace" run -o "$build/bench-sbw-run-$i" \
    > /dev/null 2>&1
done
echo "run.sh: design studies (brace study; bench/bench_study.sh)" >&2
study_args=()
[[ $with_study == 1 ]] && study_args+=(--with-study)
bash "$here/bench_study.sh" "$build" "${study_args[@]}"
/usr/bin/python3 "$here/make_results.py" "$build" "$here/RESULTS.md"
echo "run.sh: wrote $here/RESULTS.md" >&2
