# Sourced, not run: the stiff reruns of a family's loaded rows (preset reduced-FAMILY-stiff,
# kappa 1e5) against and in place of their soft runs (kappa 1e4), the recipe behind
# results/reduced-2d-mup0.*-stiff/pairwise-p/command.sh. After
#     source workflow/stiff_against_soft.sh
#     stiff_against_soft FAMILY OUT "ROW ROW..." SOFT_FIELDS...
# OUT holds, each fitted with the fast bootstrap (--bootstrap 20 --bootstrap-fits 3 --seed 7)
# and split into pairs of runs by workflow/pairwise_p.py --by run:
#   stiff-loaded   every loaded row stiff (its soft runs, every seed, left out);
#   soft-loaded    the same runs with the soft seed-1 ones instead (like for like);
#   replaced       the stiff seed-1 runs in place of the soft seed-1 ones (soft other seeds kept);
# and variants* (a fit of the soft and stiff files of the loaded rows only, for their points,
# pairwise_p.py --by file) with stiffness-bias.{png,txt} (stiff over soft Theta and mu at
# matched I). SOFT_FIELDS are the family's soft runs, every seed; the ROWs' soft seed-1 runs
# are those in results/reduced-FAMILY-subset/fields/, the stiff ones in
# results/reduced-FAMILY-stiff/fields/. Afterwards fit_family NAME FILES... adds a fit of the
# caller's own, with $soft_all, $stiff and $loaded (the rows' regular expression) set.
# Run from the repository's root with build/ built.
fit_family() {  # NAME FILES...: the fit, its p lines, and the pairs of runs
  local name=$1; shift
  build/fit/fit $fast -o $out/$name.json "$@" > $out/$name.log 2>&1
  echo "$name: $(grep -c . <<<"$(printf '%s\n' "$@")") runs"; grep -E '^p ' $out/$name.log
  /usr/bin/python3 workflow/pairwise_p.py --by run -o $out/$name-by-run.png $out/$name.points.csv > $out/$name-by-run.txt
}

source "$(dirname "${BASH_SOURCE[0]}")/row_files.sh"

stiff_against_soft() {  # FAMILY OUT "ROW..." SOFT_FIELDS...
  family=$1 out=$2
  local rows=($3) r
  shift 3
  soft_all=$(ls "$@")  # (ls sorts them: the order the committed fits were made in)
  loaded="($(IFS='|'; echo "${rows[*]}"))-"
  stiff=$(row_files results/reduced-$family-stiff/fields "${rows[@]}") || return 2
  local soft_seed1
  soft_seed1=$(row_files results/reduced-$family-subset/fields "${rows[@]}") || return 2
  fast="--family $family --theta Theta --max-I-error 0.5 --chi2-errors xy --bootstrap 20 --bootstrap-fits 3 --seed 7"
  mkdir -p $out
  fit_family stiff-loaded $(grep -v -E "fields/$loaded" <<<"$soft_all") $stiff
  fit_family soft-loaded $(grep -v -E "seed2/fields/$loaded" <<<"$soft_all")
  build/fit/fit --family $family --theta Theta --max-I-error 0.5 --bootstrap 2 --bootstrap-fits 1 --seed 7 \
    -o $out/variants.json $soft_seed1 $stiff > $out/variants.log 2>&1
  /usr/bin/python3 workflow/pairwise_p.py --by file -o $out/variants-by-file.png $out/variants.points.csv > $out/variants-by-file.txt
  cat $out/variants-by-file.txt
  /usr/bin/python3 workflow/plot_stiffness_bias.py $out/variants-by-file.json -o $out/stiffness-bias.png \
    --title "reduced-$family-stiff: stiff (kappa 1e5) over soft (kappa 1e4) at matched I" > $out/stiffness-bias.txt
  cat $out/stiffness-bias.txt
  fit_family replaced $(grep -v -E "subset/fields/$loaded" <<<"$soft_all") $stiff
}
