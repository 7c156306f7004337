#!/usr/bin/env bash
# Runs one fuzz target of a build's manifest (targets.tsv, written by CMakeLists.txt beside
# this file: name, executable, dictionary, fuzzing flags, seed folders, the library whose
# crashes are accepted and the guard target that must survive them).
# Usage: run_target.sh MANIFEST NAME replay            every seed and regression input once
#        run_target.sh MANIFEST NAME SECONDS [--fresh] fuzz for SECONDS (one job), then print
#                                   "fuzz NAME: ..." (executions, exec/s, corpus, findings)
#        run_target.sh MANIFEST NAME triage [FILE...]  a library target's triage (below) of
#                                   FILEs, default its artifacts (e.g. of a run by hand)
# Fuzzing starts from the seeds and the work corpus of earlier runs, BUILD/work/NAME, where new
# inputs go (never into the source tree); with --fresh (ctest) from the seeds alone, into a
# temporary work corpus, so that the run does not grow with earlier runs. Crash, leak, timeout
# and OOM inputs go to BUILD/artifacts/NAME/, the log to BUILD/artifacts/NAME/fuzz-0.log.
# A target with a library (fuzzed in fork mode) may fail inside that library: each crash, OOM
# or timeout input is replayed, and it is accepted when the frame its replay fails in (the
# first outside the sanitizer runtime and libc) is in the library and the guard target
# survives the input.
# Exit status: 0 no finding, 1 a finding (its input is named), 2 bad usage.
set -uo pipefail
usage="usage: run_target.sh MANIFEST NAME replay|SECONDS [--fresh]|triage [FILE...]"
manifest=${1:?$usage}
name=${2:?$usage}
mode=${3:?$usage}
fresh=${4:-}
manifest=$(realpath "$manifest")
line=$(awk -F'\t' -v n="$name" '$1 == n' "$manifest")
if [ -z "$line" ]; then echo "run_target.sh: no target '$name' in $manifest" >&2; exit 2; fi
field() { cut -f"$1" <<< "$line"; }  # (read would merge the tabs around an empty field)
binary=$(field 2) dict=$(field 3) flags=$(field 4) seed_list=$(field 5)
library=$(field 6) guard=$(field 7)
build=$(cd "$(dirname "$manifest")" && pwd)
work=$build/work/$name
artifacts=$build/artifacts/$name
mkdir -p "$work" "$artifacts"
seeds=()
IFS=: read -r -a all_seeds <<< "$seed_list"
for d in "${all_seeds[@]}"; do [ -d "$d" ] && seeds+=("$d"); done
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1
# A malloc beyond what the system can give returns NULL, as it does outside ASan (HDF5 trusts
# sizes it reads from the file and handles NULL); larger than 2 GB is still a finding (OOM).
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}:allocator_may_return_null=1"
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$(cd "$(dirname "$0")" && pwd)/lsan.supp"
common=(-rss_limit_mb=2048 -timeout=10 "-artifact_prefix=$artifacts/")

# triage FILE...: sorts a library target's finding inputs into `accepted` (a crash, OOM or
# timeout whose replay fails inside the library, which the guard target survives) and `kept`.
triage() {
  accepted=()
  kept=()
  local guard_binary f frame
  guard_binary=$(awk -F'\t' -v n="$guard" '$1 == n {print $2}' "$manifest")
  for f in "$@"; do
    case $(basename "$f") in crash-* | oom-* | timeout-*) ;; *) kept+=("$f"); continue ;; esac
    frame=$("$binary" "${common[@]}" "$f" 2>&1 | grep -E '^ +#[0-9]+ ' |
            grep -vE '__sanitizer|fuzzer::|__asan|__interceptor|__lsan|__ubsan| in (malloc|calloc|realloc|free|mem(cpy|move|set)) |libc\.so|/sysdeps/' |
            head -1)
    # The guard's child read has its own time limit (60 s): no libFuzzer timeout below it.
    if [[ $frame == *"$library"* ]] &&
       "$guard_binary" "${common[@]}" -timeout=150 "$f" > /dev/null 2>&1; then
      accepted+=("$f")
    else
      kept+=("$f")
      echo "fuzz $name: $f: not a contained $library failure; faulting frame: ${frame:-none}"
    fi
  done
}

if [ "$mode" = triage ]; then
  if [ -z "$library" ]; then echo "run_target.sh: target '$name' has no library to triage" >&2; exit 2; fi
  shift 3
  files=("$@")
  [ ${#files[@]} -gt 0 ] || mapfile -t files < <(find "$artifacts" -maxdepth 1 -type f \
                                                \( -name 'crash-*' -o -name 'oom-*' -o -name 'timeout-*' \) | sort)
  triage "${files[@]}"
  echo "triage $name: ${#accepted[@]} of ${#files[@]} inputs fail inside $library and are errors" \
       "through fuzz_$guard; findings: ${kept[*]:-none}"
  [ ${#kept[@]} -eq 0 ]
  exit $?
fi

if [ "$mode" = replay ]; then
  # No max_len: every input is run whole, however long.
  inputs=$(find "${seeds[@]}" -type f 2>/dev/null | wc -l)
  empty=$(mktemp -d)
  trap 'rm -rf "$empty"' EXIT
  if ! "$binary" "${common[@]}" -runs=0 "$empty" "${seeds[@]}" > "$artifacts/replay.log" 2>&1; then
    cat "$artifacts/replay.log"
    echo "replay $name: FAILED on one of the $inputs inputs of ${seeds[*]} (log above)"
    exit 1
  fi
  echo "replay $name: $inputs inputs of ${seeds[*]}: no finding"
  exit 0
fi

case $mode in '' | *[!0-9]*) echo "run_target.sh: SECONDS must be a whole number" >&2; exit 2 ;; esac
if [ "$fresh" = --fresh ]; then
  work=$(mktemp -d)
elif [ -n "$fresh" ]; then
  echo "$usage" >&2
  exit 2
fi
cd "$artifacts" || exit 2
log=$artifacts/fuzz-0.log
# Inputs are written to a temporary folder of this run: a child that crashed leaves its own.
TMPDIR=$(mktemp -d)
export TMPDIR
trap 'rm -rf "$TMPDIR" ${fresh:+"$work"}' EXIT
started=$(date +%s)
# shellcheck disable=SC2086  # flags: words of the manifest
"$binary" "${common[@]}" -max_total_time="$mode" -print_final_stats=1 \
  ${dict:+"-dict=$dict"} $flags "$work" "${seeds[@]}" > "$log" 2>&1
status=$?
elapsed=$(($(date +%s) - started))
findings=$(find "$artifacts" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' \
             -o -name 'timeout-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) \
             -newermt "@$started" | sort)
if [ -n "$library" ]; then
  # In fork mode the status is the last crashed job's; the findings decide instead.
  status=0
  triage $findings
  findings=${kept[*]}
  runs=$(grep -o '^#[0-9]*: cov' "$log" | tail -1 | tr -dc 0-9)
  rate=$((${runs:-0} / (elapsed > 0 ? elapsed : 1)))
  corpus=$(grep -o 'corp: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  contained=", ${#accepted[@]} inputs crashed inside $library and were errors through fuzz_$guard"
else
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -1 | cut -d' ' -f2)
  contained=""
fi
work_files=$(find "$work" -type f | wc -l)
findings=$(echo $findings)  # one line
echo "fuzz $name: ${runs:-?} executions in ${elapsed} s (${rate:-?} exec/s), corpus ${corpus:-?}" \
     "(work corpus $work_files files)$contained, finding: ${findings:-none}"
if [ $status -ne 0 ] || [ -n "$findings" ]; then
  grep -E '^(==[0-9]+==|SUMMARY|.*runtime error|    #[0-9]+ )' "$log" | head -40
  echo "fuzz $name: exit status $status; log $log"
  exit 1
fi
exit 0
