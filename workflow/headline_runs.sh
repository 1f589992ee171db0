# Sourced, not run: headline_runs FAMILY sets the array `runs` to the runs of FAMILY's
# headline collapse, as the arguments of rigid_inputs.sh and rigid_limit_family.sh after
# their FAMILY OUT: `--pairs SOFT_DIR STIFF_DIR "ROW..."` groups, the loaded rows whose
# temperatures are extrapolated to rigid contacts from runs at two stiffnesses a decade
# apart, then the runs that enter as they are (REPRODUCTION.md, "The headline in the rigid
# limit"). Returns 2 for a family without a headline. Paths are relative to the repository.
#
# Why each run enters the way it does:
#   - the shear-with-gravity rows, the chutes and the concave row carry slow regions whose
#     Theta at kappa 1e4 and 1e5 is still partly the contacts' own (S3-18's kappa series,
#     results/shortcuts/kappa/S3-18/: Theta - Theta_rigid ~ kappa^-1/2 at every I): each
#     seed with a stiff (1e5) run is paired with its soft (1e4) run of the same seed; the
#     concave row's 1e5 run is the subset's and its 1e4 run reduced-2d-concave-soft's;
#   - the slow simple shear (row 03) enters as its 3e4 run: there its Theta is already the
#     rigid one (S3-03's kappa study has 3e4 within 1% of the paper's 3.2e6; S4-03's 3e4
#     Theta lies inside its three soft seeds'), and a kappa^-1/2 extrapolation would
#     overcorrect it;
#   - the faster simple shears (06 at I ~ 0.04 and kappa 1e4, where the soft part is a few
#     percent; 09 at 1e5) enter as they are, both seeds.
# A loaded row's seed without a stiff run is left out rather than entered soft, so that
# no geometry mixes the two stiffnesses.
headline_runs() {
  local fam=$1 n loaded
  case $fam in   # (the loaded rows: shear with gravity twice, vertical and 60-degree chute)
    2d-mup0.4) n=S3 loaded="16 18 19 22" ;;
    2d-mup0.1) n=S4 loaded="12 15 18 21" ;;
    *) echo "${0##*/}: no headline runs for family $fam (2d-mup0.4, 2d-mup0.1)" >&2; return 2 ;;
  esac
  local sub=results/reduced-$fam-subset/fields stiff=results/reduced-$fam-stiff/fields
  local seed2=results/reduced-$fam-seed2/fields stiff2=results/reduced-$fam-stiff-seed2/fields
  local r seed1_rows=() seed2_rows=()
  for r in $loaded; do
    seed1_rows+=("$n-$r")
    # (a second seed enters once its stiff run has finished: its fields file exists)
    compgen -G "$stiff2/$n-$r-*.fields.h5" > /dev/null && seed2_rows+=("$n-$r")
  done
  runs=(--pairs "$sub" "$stiff" "${seed1_rows[*]}")
  [ ${#seed2_rows[@]} -gt 0 ] && runs+=(--pairs "$seed2" "$stiff2" "${seed2_rows[*]}")
  runs+=(--pairs results/reduced-2d-concave-soft/fields "$sub" "$n-25")
  runs+=("$stiff"/$n-03-*.fields.h5 "$sub"/$n-0[69]-*.fields.h5 "$seed2"/$n-0[69]-*.fields.h5)
}
