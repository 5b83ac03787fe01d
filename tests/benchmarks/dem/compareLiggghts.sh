#!/usr/bin/env bash
# compareLiggghts.sh -- time LIGGGHTS 3.8 and ccdmDem on the same settled bed, in one run.
#
#   bash tests/benchmarks/dem/compareLiggghts.sh            (about 10 min on the loaded 2-core machine)
#   QUICK=1 bash tests/benchmarks/dem/compareLiggghts.sh    (beds only, 1 repeat: about 1 min)
#   CASES="packed hertz" SETTLING=0 BOX= bash tests/benchmarks/dem/compareLiggghts.sh
#                                    (the two contact laws on the settled bed only: about 3 min)
#
# 1. Both codes step the 1600-particle bed of Table 1 that LIGGGHTS settled
#    (tests/benchmarks/peers/liggghts/out/settled.restart): LIGGGHTS reads the restart, ccdmDem reads an
#    exact (%.17g) dump of it written by LIGGGHTS here (positions and velocities; a dump has no
#    contact history, so our bed starts without tangential springs). 6 walls, dt 5e-7 s, skin
#    1e-3 m, 1000 untimed warm-up steps, 20000 timed steps; "agitated": in-plane kicks every 1000
#    steps, outside the timing; "hertz": the packed bed with the Hertz law in both codes
#    (LIGGGHTS: model.hertz.in, gran model hertz tangential history; ours: SettledBedHertz, law
#    hertzMindlin; glass E 63 GPa, nu 0.25, e 0.862, friction 0.3, same dt), and LIGGGHTS's
#    contact time and restitution of one impact (in.hertzImpact) against our law's.
#    Runs alternate (LIGGGHTS, ours, LIGGGHTS, ...) so that both see
#    the same load on the shared machine; the medians are compared (wall clock, as LIGGGHTS's
#    "Loop time"; ours also in CPU time).
# 2. Same physics: contacts (all, and those above 1 nm overlap; pair and wall), largest overlap,
#    bed height (mean bed top, mean and highest centre) and kinetic energy of both beds at the end
#    of the packed and hertz runs (LIGGGHTS writes an exact dump at its end too); SIDEBYSIDE
#    lines put them next to the timings.
# 3. ccdmDem alone: the 3-D box at BOX sizes (cost per particle-step against N) and the initial
#    packing (Settling: random insertion in the whole box, fall and settle, as in.settle), against
#    LIGGGHTS's settle run of tests/benchmarks/peers/liggghts/out (not re-run here: 10 min), scaled by the
#    slow-down of LIGGGHTS's packed bed now against its quiet-machine figure.
#
# Environment (optional): REPEATS=3  CASES="packed agitated"  BOX="10000 100000 1000000"
#   SETTLING=1 (0: skip)  QUICK=1  BUILD=build/tests  PEERS=<tests/benchmarks/peers/liggghts>  KEEP=1
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
if [ "${QUICK:-0}" = 1 ]; then
    REPEATS=${REPEATS:-1}; BOX=${BOX-}; SETTLING=${SETTLING:-0}
fi
REPEATS=${REPEATS:-3}
CASES=${CASES:-"packed agitated hertz"}
BOX=${BOX-"10000 100000 1000000"}
SETTLING=${SETTLING:-1}
BUILD=${BUILD:-$root/build/tests}
PEERS=${PEERS:-$root/tests/benchmarks/peers/liggghts}
PY=/usr/bin/python3

for f in common.in model.in model.hertz.in in.bench in.hertzImpact out/settled.restart; do
    [ -f "$PEERS/$f" ] || { echo "compareLiggghts.sh: $PEERS/$f not found (set PEERS)" >&2; exit 1; }
done
if ! command -v liggghts >/dev/null 2>&1; then
    echo "liggghts not found: installing Debian's package" >&2
    if [ "$(id -u)" = 0 ]; then SUDO=; else SUDO=sudo; fi
    $SUDO apt-get update -qq
    # --no-install-recommends: liggghts recommends paraview, not needed here
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends liggghts
fi
bench="$BUILD/benchmarks/dem/demBenchmarks"
if [ ! -x "$bench" ]; then
    cmake -S "$root/tests" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$BUILD" -j1 --target demBenchmarks >/dev/null
fi

tmp=$(mktemp -d /tmp/compareLiggghts.XXXXXX)
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$tmp"' EXIT
cp "$PEERS/common.in" "$PEERS/model.in" "$PEERS/model.hertz.in" "$PEERS/in.hertzImpact" \
   "$PEERS/out/settled.restart" "$tmp/"
cd "$tmp"
dumpfmt='modify format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g"'
# in.bench, plus an exact dump of the final state (for the same-physics check)
{ cat "$PEERS/in.bench"; echo "write_dump all custom end.dump id x y z vx vy vz radius $dumpfmt"; } > in.bench
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

# the exact bed for ccdmDem: LIGGGHTS writes the restart's particles with 17 digits
cat > in.exactdump <<EOS
include         common.in
processors      1 1 1
read_restart    settled.restart
include         model.in
run             0
write_dump      all custom exact.dump id x y z vx vy vz radius $dumpfmt
EOS
liggghts -in in.exactdump -log log.exactdump > /dev/null   # not -screen none (segfaults)

echo "# $(liggghts -log none -h 2>/dev/null | head -1)"
echo "# host: $(nproc --all) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
median() { sort -g | awk '{a[NR]=$1} END{ if (NR%2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2 }'; }
# ccdmDem's benchmark, one JSON; prints the named counters of its first benchmark
runOurs() {  # filter json-file counters...
    local filter=$1 json=$2; shift 2
    CCDM_LIGGGHTS_DUMP="$tmp/exact.dump" CCDM_RELAX_STEPS=0 "$bench" --benchmark_filter="$filter" \
        --benchmark_format=json > "$json" 2> /dev/null
    $PY - "$json" "$@" <<'EOS'
import json, sys
b = json.load(open(sys.argv[1]))["benchmarks"][0]
print(" ".join("%.10g" % b.get(k, float("nan")) for k in sys.argv[2:]))
EOS
}
# contacts (all, > 1 nm), largest overlap / d, mean bed top (columns of width d), KE,
# wall contacts with the 6 faces of the box (all; the side and bottom/top walls; the front/back
# walls > 1 nm), mean and highest centre y of a dump
dumpState() {
    $PY - "$1" <<'EOS'
import sys
import numpy as np
from scipy.spatial import cKDTree
rows = open(sys.argv[1]).read().split("ITEM: ATOMS")[1].splitlines()[1:]
a = np.array([[float(v) for v in l.split()] for l in rows if l.strip()])
x, v, r = a[:, 1:4], a[:, 4:7], a[:, 7]
pr = cKDTree(x).query_pairs(2 * r.max() * 1.01, output_type="ndarray")
d = r[pr[:, 0]] + r[pr[:, 1]] - np.linalg.norm(x[pr[:, 0]] - x[pr[:, 1]], axis=1)
col = (x[:, 0] / (2 * r)).astype(int)
top = {}
for c, t in zip(col, x[:, 1] + r):
    top[c] = max(top.get(c, -1.0), t)
m = 2750 * 4.0 / 3.0 * np.pi * r**3   # translational KE only (a dump has no spin)
lo, hi = np.array([0.0, 0.0, 0.0]), np.array([0.2, 1.0, 0.005])   # the walls (common.in)
dw = np.concatenate([r[:, None] - (x - lo), r[:, None] - (hi - x)], axis=1)
xy, z = [0, 1, 3, 4], [2, 5]   # columns of dw: x, y, z low faces, then x, y, z high faces
print("%d %d %.3g %.6f %.3g %d %d %d %.6f %.6f" % ((d > 0).sum(), (d > 1e-9).sum(), d.max() / (2 * r.min()),
      np.mean(list(top.values())), 0.5 * (m * (v**2).sum(axis=1)).sum(), (dw > 0).sum(),
      (dw[:, xy] > 0).sum(), (dw[:, z] > 1e-9).sum(), x[:, 1].mean(), x[:, 1].max()))
EOS
}

read -r lg0c lg0c9 lg0ov lg0top lg0ke lg0w lg0wxy lg0wz9 lg0ym lg0yx <<< "$(dumpState exact.dump)"
for mode in $CASES; do
    case $mode in
        packed) ours=SettledBed; lgmode=packed; lgmodel=model.in ;;
        agitated) ours=AgitatedBed; lgmode=agitated; lgmodel=model.in ;;
        hertz) ours=SettledBedHertz; lgmode=packed; lgmodel=model.hertz.in ;;
        *) echo "unknown case $mode" >&2; exit 1 ;;
    esac
    : > "lg_$mode"; : > "ours_$mode"
    for rep in $(seq 1 "$REPEATS"); do
        /usr/bin/time -f %U -o lgcpu liggghts -in in.bench -var mode "$lgmode" -var model "$lgmodel" \
            -var nsteps 20000 -var nwarm 1000 -var kick_every 1000 -var outdir . -log "log.$mode.$rep" > /dev/null
        # LIGGGHTS's own Loop time of the timed runs (between BENCH_BEGIN and BENCH_END); and its
        # CPU time: the whole process's user time over all 21000 steps (set-up included: ~1 %)
        awk -v u="$(tail -1 lgcpu)" '/^BENCH_BEGIN/{b=1; next} /^BENCH_END/{b=0}
             /^Loop time of/{all+=$9}
             b && /^Loop time of/{t+=$4; s+=$9; n=$12}
             /^BENCH_STATE/{c=$3}
             END {printf "%.6g %d %.6g\n", 1e9*t/(s*n), c, 1e9*u/(all*n)}' "log.$mode.$rep" >> "lg_$mode"
        [ "$lgmode" = packed ] && cp end.dump "lg_end_$mode.dump"
        runOurs "^$ours/" "ours_$mode.$rep.json" ns_per_particle_step pp_contacts \
            cpu_ns_per_particle_step pp_contacts_over_1nm max_overlap_d bed_top_mean_m ke_J \
            wall_contacts wall_contacts_xy wall_contacts_z_over_1nm centre_y_mean_m centre_y_max_m \
            t_contact_pp_us t_contact_wall_us >> "ours_$mode"
    done
    lg=$(awk '{print $1}' "lg_$mode" | median)
    us=$(awk '{print $1}' "ours_$mode" | median)
    uscpu=$(awk '{print $3}' "ours_$mode" | median)
    lgcpu=$(awk '{print $3}' "lg_$mode" | median)
    lgall=$(awk '{printf "%s%.1f", (NR>1?",":""), $1}' "lg_$mode")
    usall=$(awk '{printf "%s%.1f", (NR>1?",":""), $1}' "ours_$mode")
    # speed-up of each repeat (LIGGGHTS's run and ours right after it), wall and CPU
    perrep=$(paste "lg_$mode" "ours_$mode" | awk -v n="$(awk '{print NF; exit}' "lg_$mode")" \
        '{printf "%s%.2f/%.2f", (NR>1?", ":""), $1/$(n+1), $3/$(n+3)}')
    lgc=$(tail -1 "lg_$mode" | awk '{print $2}')
    usc=$(tail -1 "ours_$mode" | awk '{print $2}')
    awk -v m="$mode" -v lg="$lg" -v us="$us" -v uc1="$uscpu" -v lc1="$lgcpu" -v la="$lgall" -v ua="$usall" -v lc="$lgc" -v uc="$usc" -v r="$REPEATS" -v pr="$perrep" 'BEGIN {
        printf "COMPARE %-9s LIGGGHTS %.1f ns/particle-step wall (median of %d: %s; cpu %.1f; pp contacts at end %d)\n", m, lg, r, la, lc1, lc
        printf "COMPARE %-9s ccdmDem  %.1f ns/particle-step wall (median of %d: %s; cpu %.1f; pp contacts at end %d)\n", m, us, r, ua, uc1, uc
        printf "COMPARE %-9s speed-up %.2fx (wall), %.2fx (cpu) of the medians; each repeat (wall/cpu): %s\n", m, lg/us, lc1/uc1, pr
        # LIGGGHTS on the quiet machine (tests/benchmarks/peers/liggghts/out/summary.txt): 255.1 us/step
        # packed, 171.5 agitated; as a load meter it scales ours to that machine state
        # (no quiet-machine LIGGGHTS figure for the Hertz law: not normalised)
        if (m != "hertz") {
            q = (m == "packed") ? 159.4 : 107.2
            printf "COMPARE %-9s ccdmDem load-normalised: %.1f ns/particle-step (ours x LIGGGHTS quiet %.1f / LIGGGHTS now)\n", m, us*q/lg, q }}'
    if [ "$lgmode" = packed ]; then
        read -r lgc lgc9 lgov lgtop lgke lgw lgwxy lgwz9 lgym lgyx <<< "$(dumpState "lg_end_$mode.dump")"
        read -r _ usc _ usc9 usov ustop uske usw uswxy uswz9 usym usyx ustcp ustcw <<< "$(tail -1 "ours_$mode")"
        echo "SAMEPHYSICS $mode start (LIGGGHTS restart): pp contacts $lg0c (>1 nm: $lg0c9), wall contacts $lg0w (side/bottom walls: $lg0wxy; front/back > 1 nm: $lg0wz9), max overlap $lg0ov d, bed top mean $lg0top m, centre y mean $lg0ym max $lg0yx m"
        echo "SAMEPHYSICS $mode end LIGGGHTS: pp contacts $lgc (>1 nm: $lgc9), wall contacts $lgw (side/bottom walls: $lgwxy; front/back > 1 nm: $lgwz9), max overlap $lgov d, bed top mean $lgtop m, centre y mean $lgym max $lgyx m, KE(transl.) $lgke J"
        echo "SAMEPHYSICS $mode end ccdmDem : pp contacts $usc (>1 nm: $usc9), wall contacts $usw (side/bottom walls: $uswxy; front/back > 1 nm: $uswz9), max overlap $usov d, bed top mean $ustop m, centre y mean $usym max $usyx m, KE(transl.+rot.) $uske J"
        echo "SAMEPHYSICS $mode ccdmDem's law: contact time $ustcp us pair, $ustcw us wall (hertz: at 0.2 m/s), dt 0.5 us"
        if [ "$mode" = hertz ]; then
            # LIGGGHTS's own Hertz impacts at 0.2 m/s (in.hertzImpact, dt 1e-8 s): same law, same
            # t_c and e as ours? (ours: the law's t_c above, e 0.862 by construction)
            liggghts -in in.hertzImpact -var vimp 0.2 -var dt 1e-8 -log log.impact > /dev/null
            awk -v dt=1e-8 -v tp="$ustcp" -v tw="$ustcw" 'NR > 1 {
                if ($1 < 0) { np++; if (!pin) { pin = 1; vpin = pv } } else if (pin && !pout) { pout = 1; vpout = $2 }
                if ($3 < 0) { nw++; if (!win) { win = 1; vwin = pw } } else if (win && !wout) { wout = 1; vwout = $4 }
                pv = $2; pw = $4 }
                END {
                printf "SAMEPHYSICS hertz LIGGGHTS impact at 0.2 m/s: pair t_c %.2f us (ours %.2f), e %.4f; wall t_c %.2f us (ours %.2f), e %.4f (gravity: -0.1 %%); ours e 0.862\n",
                    1e6 * np * dt, tp, -vpout / vpin, 1e6 * nw * dt, tw, -vwout / vwin }' impact.trace
        fi
        # one block per case: LIGGGHTS, ccdmDem and their ratio side by side
        awk -v m="$mode" -v lg="$lg" -v us="$us" -v lc="$lgcpu" -v uc="$uscpu" \
            -v a1="$lgc" -v b1="$usc" -v a2="$lgc9" -v b2="$usc9" -v a3="$lgw" -v b3="$usw" -v a4="$lgwxy" -v b4="$uswxy" -v a8="$lgwz9" -v b8="$uswz9" \
            -v a5="$lgtop" -v b5="$ustop" -v a6="$lgym" -v b6="$usym" -v a7="$lgyx" -v b7="$usyx" 'BEGIN {
            f = "SIDEBYSIDE %-7s %-40s %12s %12s %9s\n"; g = "SIDEBYSIDE %-7s %-40s %12.6g %12.6g %9.4f\n"
            printf f, m, "quantity (end of the run)", "LIGGGHTS", "ccdmDem", "ours/LG"
            printf g, m, "ns/particle-step wall (ratio: speed-up)", lg, us, lg/us
            printf g, m, "ns/particle-step CPU (ratio: speed-up)", lc, uc, lc/uc
            printf g, m, "pair contacts (overlap > 0)", a1, b1, b1/a1
            printf g, m, "pair contacts (overlap > 1 nm)", a2, b2, b2/a2
            printf g, m, "wall contacts (overlap > 0)", a3, b3, b3/a3
            printf g, m, "  of them side/bottom walls", a4, b4, b4/a4
            printf g, m, "  front/back walls (overlap > 1 nm)", a8, b8, (a8 > 0) ? b8/a8 : 0
            printf g, m, "bed top mean [m]", a5, b5, b5/a5
            printf g, m, "particle centre y, mean [m]", a6, b6, b6/a6
            printf g, m, "particle centre y, max [m]", a7, b7, b7/a7 }'
    fi
    [ "$mode" = packed ] && lgpacked=$lg
done

for n in $BOX; do
    read -r ns cpu np nc nb <<< "$(runOurs "^Box3D/$n/" box_$n.json ns_per_particle_step \
        cpu_ns_per_particle_step particles pp_contacts list_builds)"
    printf "BOX3D N=%-8s ccdmDem %.1f ns/particle-step (cpu %.1f; %d particles, %d contacts at end, %d list builds)\n" \
        "$n" "$ns" "$cpu" "$np" "$nc" "$nb"
done

if [ "$SETTLING" = 1 ]; then
    read -r wall cpu tset nc nc9 top ov <<< "$(runOurs '^Settling' settling.json wall_s cpu_s \
        settle_time_s pp_contacts pp_contacts_over_1nm bed_top_mean_m max_overlap_d)"
    lgwall=$(cat "$PEERS/out/settle_wall_s" 2>/dev/null || echo nan)
    printf "SETTLING ccdmDem  %.1f s wall (cpu %.1f s), settled at t = %.2f s (+0.02 s relaxation), pp contacts %d (>1 nm: %d), bed top mean %.4f m, max overlap %.2g d\n" \
        "$wall" "$cpu" "$tset" "$nc" "$nc9" "$top" "$ov"
    echo "SETTLING LIGGGHTS $lgwall s wall on the quiet machine (tests/benchmarks/peers/liggghts/out: settled at t = 1.01 s, 3139 contacts, bed top mean 0.1818 m)"
    if [ -n "${lgpacked:-}" ]; then
        # LIGGGHTS's packed bed took 159.4 ns/particle-step on the quiet machine (out/summary.txt)
        awk -v w="$wall" -v lw="$lgwall" -v lp="$lgpacked" 'BEGIN {
            s = lp/159.4; printf "SETTLING LIGGGHTS scaled to the load of this run (x%.2f, its packed bed now/then): %.0f s; ccdmDem is %.1fx faster\n", s, lw*s, lw*s/w }'
    fi
fi
echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
