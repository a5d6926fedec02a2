#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang in build-fuzz and runs each for SECONDS
# seconds (default 10) on a copy of its seed corpus, kept in build-fuzz/fuzz/<target>/corpus
# (the committed corpus in tests/fuzz/corpus is only read). Prints one line per target; exits
# non-zero when a fuzzer finds a crash (the input is left in build-fuzz/fuzz/<target>/artifacts,
# the log in build-fuzz/fuzz/<target>/log.txt) or the build fails.
#
#   scripts/fuzz.sh [SECONDS]
#
# Reproduce a crash: build-fuzz/tests/fuzz/vmrd_<target>_fuzz build-fuzz/fuzz/<target>/artifacts/crash-...
set -euo pipefail

seconds="${1:-10}"
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 [SECONDS]   (a whole number of seconds per target, default 10)" >&2
  exit 2
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
export CC="${CC:-clang}" CXX="${CXX:-clang++}"
targets=(annotation coco grasp image_set predictions validate regrad script)

mkdir -p "$build"
generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi
# RelWithDebInfo with -O1: readable stacks, and assertions stay on.
cmake -S "$root" -B "$build" "${generator[@]}" \
  -DCMAKE_C_COMPILER="$CC" -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DVMRD_FUZZ=ON -DVMRD_BUILD_TESTS=OFF -DVMRD_BUILD_BENCHMARKS=OFF -DVMRD_BUILD_APPS=OFF \
  -DVMRD_BUILD_DOCS_EXAMPLES=OFF -DVMRD_WITH_GUI=OFF -DVMRD_WITH_TORCH=OFF > "$build/fuzz-configure.log" 2>&1 || {
  cat "$build/fuzz-configure.log" >&2
  echo "fuzz.sh: configuring $build failed" >&2
  exit 1
}

bins=()
for t in "${targets[@]}"; do bins+=("vmrd_${t}_fuzz"); done
if ! cmake --build "$build" --target "${bins[@]}" > "$build/fuzz-build.log" 2>&1; then
  cat "$build/fuzz-build.log" >&2
  echo "fuzz.sh: building the fuzz targets failed" >&2
  exit 1
fi

# UBSan reports in the library are recoverable as it is compiled; make them fatal so the fuzzer
# counts them as crashes.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"

failed=0
details=()
for t in "${targets[@]}"; do
  work="$build/fuzz/$t"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp -f "$root/tests/fuzz/corpus/$t/"* "$work/corpus/"
  log="$work/log.txt"
  rc=0
  (cd "$work" && "$build/tests/fuzz/vmrd_${t}_fuzz" -max_total_time="$seconds" -timeout=30 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/artifacts/" corpus) \
    > "$log" 2>&1 || rc=$?
  runs="$(sed -n 's/^stat::number_of_executed_units: *\([0-9]*\).*/\1/p' "$log" | tail -n 1)"
  [[ -n "$runs" ]] || runs="$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$log" | tail -n 1)"
  [[ -n "$runs" ]] || runs="?"
  corpus_files="$(find "$work/corpus" -type f | wc -l)"
  if [[ $rc -eq 0 ]]; then
    echo "$t: ok, $runs runs in ${seconds} s, corpus $corpus_files files"
  else
    failed=1
    artifact="$(grep -o "Test unit written to .*" "$log" | tail -n 1 | sed 's/Test unit written to //')"
    echo "$t: CRASH (exit $rc) after $runs runs; input: ${artifact:-none written}; log: $log"
    details+=("$t")
  fi
done

for t in "${details[@]}"; do
  echo
  echo "==== $t: end of $build/fuzz/$t/log.txt ===="
  tail -n 60 "$build/fuzz/$t/log.txt"
done
exit "$failed"
