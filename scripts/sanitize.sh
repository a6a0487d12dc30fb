#!/usr/bin/env bash
# CI's sanitizer jobs (.ci/run runs them after the test suite); each builds with clang, only the
# targets it runs, in a build folder of its own, and fails on the first report:
#   thread   ThreadSanitizer over the DEM tests, in build-tsan/ (libdem and test_dem only);
#   address  AddressSanitizer + UndefinedBehaviorSanitizer over the fast suites, in build-asan/.
# Usage: scripts/sanitize.sh [thread] [address]   (both when none is named)
# README, "Sanitizers and clang-tidy", says which tests each job runs and why.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/install-deps.sh" --sanitize

jobs=("$@")
[ ${#jobs[@]} -gt 0 ] || jobs=(thread address)

configure() {  # <build folder> <REPOSE_SANITIZE>
  cmake -S "$root" -B "$1" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DREPOSE_SANITIZE="$2" -DREPOSE_BUILD_BENCH=OFF >/dev/null
}

say() { echo "sanitize: $*"; }

thread_job() {
  local build="$root/build-tsan" start=$SECONDS
  configure "$build" thread
  cmake --build "$build" --target test_dem --parallel "$(nproc)"
  say "thread: build $((SECONDS - start)) s"
  start=$SECONDS
  # Archer (LLVM's OpenMP tool for TSan) tells TSan where libomp's barriers, fork and join order
  # the threads; without it every parallel region reports races that are not there. It is named
  # here rather than left to libomp's search, and a run of 2 and 3 threads checks that it is on.
  export OMP_TOOL_LIBRARIES
  OMP_TOOL_LIBRARIES="$(clang++ -print-resource-dir)/../../libarcher.so"
  export TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1"
  local archer
  archer=$(ARCHER_OPTIONS=verbose=1 "$build/tests/test_dem" -tc='dem world: a body that goes too fast*' 2>&1 || true)  # a race is ctest's to report
  if [[ $archer != *"Archer detected OpenMP application with TSan"* ]]; then
    say "error: Archer ($OMP_TOOL_LIBRARIES) is not active: TSan would report OpenMP's own synchronisation" >&2
    return 1
  fi
  # The tests that name their thread counts (determinism, world: 1, 2 and 3 threads) and the rest
  # on OMP_NUM_THREADS=2; the settling beds (400 spheres, below parallelThreshold) run on one
  # thread and take a third of the time. Then on 3 threads the tests whose teams follow
  # OMP_NUM_THREADS: the cell list of 1,500 clumps and the clump types' mass-property integrals.
  OMP_NUM_THREADS=2 ctest --test-dir "$build" -L dem -E 'dem settling:' \
    --output-on-failure --parallel "$(nproc)" --timeout 900
  OMP_NUM_THREADS=3 ctest --test-dir "$build" -L dem -R 'dem (neighbours: cell list|world: .*clump types)' \
    --output-on-failure --parallel "$(nproc)" --timeout 900
  say "thread: tests $((SECONDS - start)) s"
}

address_job() {
  local build="$root/build-asan" start=$SECONDS
  local suites=(doe image io heap material calibrate dem)
  configure "$build" address
  cmake --build "$build" --target "${suites[@]/#/test_}" --parallel "$(nproc)"
  say "address: build $((SECONDS - start)) s"
  start=$SECONDS
  export ASAN_OPTIONS="detect_stack_use_after_return=1"
  export UBSAN_OPTIONS="print_stacktrace=1"
  export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp"
  # libimage opens OSMesa with dlopen and closes it; preloaded, it stays mapped to the end, where
  # LeakSanitizer can name it on the stacks of its own leaks (scripts/lsan.supp).
  local osmesa
  osmesa=$(ldconfig -p | awk '/libOSMesa\.so\.8 /{print $NF; exit}')
  # Left out, for their time (about 10 minutes together here), not their code: the long DEM runs
  # (settling beds, and the determinism runs of 3,000 steps whose threads the TSan job checks)
  # and the photo-like heap sweeps, which repeat the pipeline the other image tests run.
  local slow='dem (settling:|determinism: (1,? |advance\(n\) gives))|photo-like synthetic heaps:'
  OMP_NUM_THREADS=2 LD_PRELOAD="$osmesa" ctest --test-dir "$build" -L "^($(IFS='|'; echo "${suites[*]}"))\$" -E "$slow" \
    --output-on-failure --parallel "$(nproc)" --timeout 900
  say "address: tests $((SECONDS - start)) s"
}

for job in "${jobs[@]}"; do
  case "$job" in
    thread) thread_job ;;
    address) address_job ;;
    *)
      echo "sanitize: error: unknown job $job (known: thread, address)" >&2
      exit 2
      ;;
  esac
done
