#!/usr/bin/env bash
# Repose vs LIGGGHTS-PUBLIC 3.8 on the heap-lift problem (docs/PERFORMANCE.md "DEM vs LIGGGHTS").
# Benchmarking only, not CI: installs the Debian package `liggghts` when it is missing, builds
# Repose (Release), then for each of --runs repetitions runs, in turn,
#   case 1 (2,000 spheres r 3 mm):  LIGGGHTS lift, Repose 1 thread, Repose 2 threads
#   case 2 (400 clumps x 10):       LIGGGHTS fill+settle+lift, Repose 1 thread, Repose 2 threads
# from the same settled packing (LIGGGHTS fills and settles; its dump is Repose's start), then per
# case one Repose lift that alternates between 1 and 2 threads every 2,000 steps
# (bench_heap_lift --interleave), which times both thread counts in the same minutes of a noisy
# host. It prints per case the median wall time and sphere-steps/s of each code and the ratios,
# and the interleaved 2-thread speedups, and after each round what the host gives two threads of
# code that shares nothing (bench_host_ceiling: the ceiling of any 2-thread speedup) and what one
# cache line's round trip between the two threads costs (what data shared at the blocks' boundary
# pays; on a VM it moves with where the host puts the vCPUs). Then it runs the scaling benchmark
# (2k, 8k, 32k spheres), each size alone and then the sizes interleaved in the same minutes
# (bench_scaling_interleaved), on 1 and 2 threads.
#
#   bench/liggghts/run_comparison.sh [--runs 3] [--build-dir build-bench] [--work-dir DIR]
#                                    [--lift-s 0.5] [--skip-install] [--skip-scaling]
#                                    [--reuse-fill]   (keep case 1's settled packing from an earlier run in --work-dir)
#                                    [--tangential mindlin_projected|mindlin]   (Repose's spring update. The
#                                     default is LIGGGHTS' own, so that both codes solve the same physics, as
#                                     issue 4 asks: the spring's normal part dropped, its length not restored.
#                                     "mindlin", Repose's default for calibrations, also restores the length:
#                                     a square root and a division more per contact; docs/PERFORMANCE.md)
#
# On a machine shared with other work, set OMP_WAIT_POLICY=passive: spinning OpenMP threads
# whose partner waits for a core make the 2-thread runs many times slower (docs/PERFORMANCE.md).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
runs=3
build="$root/build-bench"
work=""
lift_s=0.5
install=1
scaling=1
reuse_fill=0
tangential=mindlin_projected
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --build-dir) build=$2; shift 2 ;;
    --work-dir) work=$2; shift 2 ;;
    --lift-s) lift_s=$2; shift 2 ;;
    --skip-install) install=0; shift ;;
    --skip-scaling) scaling=0; shift ;;
    --reuse-fill) reuse_fill=1; shift ;;
    --tangential) tangential=$2; shift 2 ;;
    *) echo "run_comparison.sh: error: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ -n "$work" ]] || work=$(mktemp -d /tmp/repose-vs-liggghts.XXXXXX)
mkdir -p "$work"
build=$(realpath -m "$build")  # the runs happen inside $work
work=$(realpath "$work")
results="$work/results.jsonl"
: > "$results"

if ! command -v liggghts >/dev/null; then
  if [[ $install -eq 0 ]]; then echo "run_comparison.sh: error: liggghts not installed (drop --skip-install)" >&2; exit 1; fi
  sudo=""; [[ $(id -u) -eq 0 ]] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq liggghts
fi

echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(free -g | awk '/Mem:/{print $2}') GiB"
echo "== $(liggghts -log none -h 2>/dev/null | head -1)"
echo "== Repose tangential model: $tangential"
echo "== load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target bench_heap_lift bench_dem_scaling bench_scaling_interleaved bench_host_ceiling -j2

cd "$work"
cp "$here"/material.in "$here"/heap_walls.in "$here"/in.lattice_scaling "$here"/in.spheres_fill "$here"/in.spheres_lift "$here"/in.clumps "$here"/seed10.multisphere .
python3 "$here/make_cylinder_stl.py" cylinder.stl

# LIGGGHTS' screen output goes to files: `-screen none` crashes 3.8 while it reads an STL
# (it prints to the null screen). "Loop time of T on ..." of the last run command in a log.
loop_time() { grep '^Loop time of' "$1" | tail -1 | awk '{print $4}'; }
# CPU seconds of the lift: utime + stime of the LIGGGHTS process, written by the decks'
# `shell` commands before and after the lift run.
lift_cpu() { awk -v tck="$(getconf CLK_TCK)" 'NR==FNR {b=$14+$15; next} {printf "%.2f", ($14+$15-b)/tck}' lift_cpu_before.stat lift_cpu_after.stat; }
record() { echo "{\"code\": \"liggghts\", \"case\": \"$1\", \"threads\": 1, \"spheres\": $2, \"steps\": $3, \"wall_s\": $4, \"cpu_s\": $5}" >> "$results"; }
atoms_steps() { grep '^Loop time of' "$1" | tail -1 | awk '{print $12, $9}'; }

if [[ $reuse_fill -eq 1 && -f spheres_settled.restart && -f spheres_settled.dump ]]; then
  echo "== case 1: reusing the settled packing in $work"
else
  echo "== case 1: filling and settling 2,000 spheres (LIGGGHTS, untimed)"
  liggghts -in in.spheres_fill -var stl cylinder.stl -var out spheres_settled -var settle_s 0.6 -log fill.log > fill.screen
fi

for run in $(seq 1 "$runs"); do
  echo "== run $run/$runs (load $(cut -d' ' -f1-3 /proc/loadavg))"
  liggghts -in in.spheres_lift -var stl cylinder.stl -var restart spheres_settled.restart -var out spheres_final -var lift_s "$lift_s" \
    -log "spheres_lift_$run.log" > "spheres_lift_$run.screen"
  read -r n steps < <(atoms_steps "spheres_lift_$run.log")
  record spheres "$n" "$steps" "$(loop_time "spheres_lift_$run.log")" "$(lift_cpu)"
  for t in 1 2; do
    "$build/bench/bench_heap_lift" --tangential "$tangential" --case spheres --dump spheres_settled.dump --compare-dump spheres_final.dump \
      --threads "$t" --lift-s "$lift_s" --json | sed 's/^{/{"code": "repose", /' >> "$results"
  done
  "$build/bench/bench_heap_lift" --tangential "$tangential" --case spheres --dump spheres_settled.dump --threads 2 --interleave 2000 \
    --lift-s "$lift_s" --json | sed 's/^{/{"code": "repose-interleaved", /' >> "$results"

  liggghts -in in.clumps -var stl cylinder.stl -var template seed10.multisphere -var out clumps -var settle_s 0.8 -var lift_s "$lift_s" \
    -log "clumps_$run.log" > "clumps_$run.screen"
  read -r n steps < <(atoms_steps "clumps_$run.log")
  record clumps "$n" "$steps" "$(loop_time "clumps_$run.log")" "$(lift_cpu)"
  for t in 1 2; do
    "$build/bench/bench_heap_lift" --tangential "$tangential" --case clumps --dump clumps_settled.dump --template seed10.multisphere \
      --compare-dump clumps_final.dump --threads "$t" --lift-s "$lift_s" --json | sed 's/^{/{"code": "repose", /' >> "$results"
  done
  "$build/bench/bench_heap_lift" --tangential "$tangential" --case clumps --dump clumps_settled.dump --template seed10.multisphere --threads 2 \
    --interleave 2000 --ceiling --lift-s "$lift_s" --json | sed 's/^{/{"code": "repose-interleaved", /' >> "$results"
  # What the host gives two threads of any code in these minutes (no shared data at all).
  "$build/bench/bench_host_ceiling" --rounds 15 --slice-ms 150 --json |
    sed 's/^{/{"code": "host-ceiling", "case": "host", "threads": 2, /' >> "$results"
done
echo "== load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"

python3 - "$results" <<'EOF'
import json, statistics, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
def pick(code, case, threads):
    return [r for r in rows if r["code"] == code and r["case"] == case and r["threads"] == threads]
def med(rs, key):
    return statistics.median(r[key] for r in rs)
print()
print("Rates in sphere-steps/s: 'wall' from wall-clock time, 'cpu' from process CPU time (summed over threads).")
print("%-8s %-17s %7s %6s %8s %8s %11s %11s %10s %10s" % ("case", "code", "spheres", "steps", "wall s", "cpu s", "rate wall", "rate cpu", "ratio wall", "ratio cpu"))
for case in ("spheres", "clumps"):
    lg = pick("liggghts", case, 1)
    if not lg:
        continue
    n, steps = lg[0]["spheres"], lg[0]["steps"]
    base_w, base_c = n * steps / med(lg, "wall_s"), n * steps / med(lg, "cpu_s")
    print("%-8s %-17s %7d %6d %8.2f %8.2f %11.3e %11.3e %10s %10s" % (case, "LIGGGHTS", n, steps, med(lg, "wall_s"), med(lg, "cpu_s"), base_w, base_c, "1.00", "1.00"))
    one = None
    for t in (1, 2):
        rp = pick("repose", case, t)
        if not rp:
            continue
        n, steps = rp[0]["spheres"], rp[0]["steps"]
        rw, rc = n * steps / med(rp, "wall_s"), n * steps / med(rp, "cpu_s")
        one = rw if t == 1 else one
        note = "" if t == 1 else "   2 threads / 1 thread (wall): %.2f" % (rw / one)
        print("%-8s %-17s %7d %6d %8.2f %8.2f %11.3e %11.3e %10.2f %10.2f%s" % (case, "Repose %d thread%s" % (t, "s" if t > 1 else ""), n, steps, med(rp, "wall_s"),
                                                                           med(rp, "cpu_s"), rw, rc, rw / base_w, rc / base_c, note))
    il = pick("repose-interleaved", case, 2)
    if il:
        print("%-8s 2 threads / 1 thread, interleaved every %d steps in one run: %s (median %.2f)" % (case, il[0]["interleaved"]["chunk_steps"],
              ", ".join("%.2f" % r["interleaved"]["speedup"] for r in il), statistics.median(r["interleaved"]["speedup"] for r in il)))
        ceil = [r["interleaved"]["host_ceiling"] for r in il if r["interleaved"].get("host_ceiling")]
        if ceil:
            print("%-8s host ceiling between those chunks (fp kernel, no shared data): %s" % (case, ", ".join("%.2f" % c["fp_speedup"] for c in ceil)))
            trips = [c["line_round_trip_ns"] for c in ceil if "line_round_trip_ns" in c]
            if trips:
                print("%-8s one cache line's round trip between the threads after those chunks, ns (min/median/max): %s" % (
                    case, ", ".join("%.0f/%.0f/%.0f" % tuple(t) for t in trips)))
    h = pick("repose", case, 1)[-1]
    print("         heap after the lift: Repose   %s\n                              LIGGGHTS %s" % (h["repose_heap"], h["liggghts_heap"]))
hc = pick("host-ceiling", "host", 2)
if hc:
    print("host ceiling, 2 T1 / T2 of kernels with no shared data, after each round's clump runs (bench_host_ceiling, medians):")
    for k in ("alu", "fp", "memory"):
        print("         %-7s %s" % (k, ", ".join("%.2f" % r["speedup_2_threads"][k]["median"] for r in hc)))
    if all("line_round_trip_ns" in r for r in hc):
        print("         %-7s %s   (ns per round trip of one cache line between the threads, medians)" % (
            "line", ", ".join("%.0f" % r["line_round_trip_ns"]["median"] for r in hc)))
    # An fp kernel that gains nothing from a second thread: the host ran both on one core (the two
    # hardware threads of one core, where the line's round trip is short), and that round's
    # 2-thread figures say nothing about the code.
    void = [i + 1 for i, r in enumerate(hc) if r["speedup_2_threads"]["fp"]["median"] < 1.3]
    if void:
        print("         round(s) %s: the host gave both threads one core (fp < 1.3); their 2-thread figures are void" %
              ", ".join(str(i) for i in void))
print("\nmedians of %d run(s); raw rows in %s" % (len(pick("liggghts", "spheres", 1)), sys.argv[1]))
EOF

if [[ $scaling -eq 1 ]]; then
  echo "== scaling: one step of N stacked spheres (cost per sphere-step should stay flat)"
  "$build/bench/bench_dem_scaling" --benchmark_counters_tabular=true
  echo "== scaling, the sizes interleaved: their ratio in the same minutes of the host"
  for threads in 1 2; do
    for order in "" --shuffled; do
      "$build/bench/bench_scaling_interleaved" --threads "$threads" $order
    done
  done
  # LIGGGHTS on the same lattice (in.lattice_scaling), the sizes in turn within each round: whether
  # its cost per sphere-step bends at 32k on this host as well.
  echo "== scaling, LIGGGHTS on the same lattice (1 thread; ratio: rate / the round's 2k rate)"
  printf "%6s %8s %6s %8s %10s %7s\n" round spheres steps "wall s" "M s-st/s" ratio
  for round in 1 2 3; do
    first=""
    for nx in 14 28 56; do
      liggghts -in in.lattice_scaling -var nx "$nx" -var steps 1000 -log "lattice_$nx.log" > "lattice_$nx.screen"
      read -r n steps < <(atoms_steps "lattice_$nx.log")
      wall=$(loop_time "lattice_$nx.log")
      rate=$(awk -v n="$n" -v s="$steps" -v t="$wall" 'BEGIN {printf "%.3f", n * s / t / 1e6}')
      [[ -n "$first" ]] || first=$rate
      printf "%6d %8d %6d %8.2f %10.2f %7.3f\n" "$round" "$n" "$steps" "$wall" "$rate" "$(awk -v a="$rate" -v b="$first" 'BEGIN {print a / b}')"
    done
  done
fi
