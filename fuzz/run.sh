#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 60), one after another, from a copy of its
# seeds in fuzz/corpus, so the repository's corpus is never written. Exits non-zero when any
# target finds a crash, a hang (an input over 10 s) or memory over 2 GiB, after printing the
# input. Usage: fuzz/run.sh BUILD_DIR [SECONDS]   (BUILD_DIR configured with -DWAYMARK_FUZZ=ON)
# libFuzzer's random seed is WAYMARK_FUZZ_SEED, 1 unless set: CI's runs then try the same inputs
# in the same order every time (as many as the time allows), so a stop fails for a regression of
# waymark's, not for a find of chance in a decoder of OpenCV's; WAYMARK_FUZZ_SEED=0 draws a new
# seed per run, for fuzzing by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: fuzz/run.sh BUILD_DIR [SECONDS]}
seconds=${2:-60}
seed=${WAYMARK_FUZZ_SEED:-1}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=()
for corpus in fuzz/corpus/*/; do
  target=$(basename "$corpus")
  mkdir -p "$work/$target/corpus" "$work/$target/findings"
  cp -r "$corpus". "$work/$target/corpus/"
  dict=()
  if [ -f "fuzz/$target.dict" ]; then dict=(-dict="fuzz/$target.dict"); fi
  echo "-- ${target}_fuzz: ${seconds} s from $(ls "$corpus" | wc -l) seeds"
  # -close_fd_mask=1 keeps the targets' own stdout quiet. The sanitizers report to a file, since
  # the image decoders run with standard error captured (io/internal/decoder_messages.h). The
  # detectors and decoders run in milliseconds on these sizes, so 10 s is a hang.
  report="log_path=$work/$target/sanitizer"
  if ! ASAN_OPTIONS="$report" UBSAN_OPTIONS="print_stacktrace=1:$report" \
    "$build/fuzz/${target}_fuzz" "$work/$target/corpus" "${dict[@]}" -seed="$seed" \
    -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -close_fd_mask=1 \
    -artifact_prefix="$work/$target/findings/" 2>"$work/$target/log"; then
    failed+=("$target")
    tail -n 60 "$work/$target/log"
    cat "$work/$target"/sanitizer* 2>/dev/null | head -n 80 || true
    for finding in "$work/$target/findings"/*; do
      echo "input $(basename "$finding") (base64):"
      base64 "$finding" | head -c 20000
      echo
    done
  fi
  grep -E '^(#[0-9]+.*DONE|stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb))' \
    "$work/$target/log" || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz targets that failed: ${failed[*]}"
  exit 1
fi
echo "fuzz targets: all $(ls -d fuzz/corpus/*/ | wc -l) ran ${seconds} s without a finding"
