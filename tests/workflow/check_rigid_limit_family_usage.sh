#!/usr/bin/env bash
# rigid_limit_family.sh (or rigid_inputs.sh, which reads its runs alike through
# pair_groups.sh) refuses, with exit 2 and before writing anything, a row
# that has no fields file (or two) in the soft or the stiff folder of any
# --pairs group, a missing OTHER file, a call without --pairs, and too few
# arguments (a second group short of its rows included); stiff_against_soft.sh's row_files, which
# the stiff presets' pairwise-p recipes share, refuses the same rows (status 2)
# and lists a good one.  usage: SCRIPT SCRATCH_DIR
set -u
script=$1 dir=$2
rm -rf "$dir"; mkdir -p "$dir/soft" "$dir/stiff"
touch "$dir/soft/S9-01-a.seed1.fields.h5" "$dir/stiff/S9-01-a.seed1.fields.h5" \
      "$dir/soft/S9-02-a.seed1.fields.h5" "$dir/soft/S9-02-b.seed1.fields.h5" "$dir/stiff/S9-02-a.seed1.fields.h5"
fail=0
expect_2() {  # WHAT ARGS...: the script must exit 2, name the problem on stderr, and leave OUT unmade
  local what=$1; shift
  "$script" "$@" > "$dir/stdout" 2> "$dir/stderr"; local rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL $what: exit $rc, want 2"; fail=1; fi
  if ! grep -q "${script##*/}\|usage" "$dir/stderr"; then echo "FAIL $what: no message"; cat "$dir/stderr"; fail=1; fi
  if [ -e "$dir/out" ] || compgen -G "$dir/.out.*" > /dev/null; then echo "FAIL $what: wrote $dir/out"; fail=1; rm -rf "$dir/out" "$dir"/.out.*; fi
}
expect_2 "row missing from stiff" 2d-mup0.4 "$dir/out" --pairs "$dir/soft" "$dir/stiff" "S9-03"
expect_2 "row twice in soft" 2d-mup0.4 "$dir/out" --pairs "$dir/soft" "$dir/stiff" "S9-01 S9-02"
expect_2 "missing other" 2d-mup0.4 "$dir/out" --pairs "$dir/soft" "$dir/stiff" "S9-01" "$dir/nothing.fields.h5"
expect_2 "too few arguments" 2d-mup0.4 "$dir/out" --pairs "$dir/soft"
expect_2 "second group short" 2d-mup0.4 "$dir/out" --pairs "$dir/soft" "$dir/stiff" "S9-01" --pairs "$dir/soft" "$dir/stiff"
expect_2 "row missing from a second group" 2d-mup0.4 "$dir/out" --pairs "$dir/soft" "$dir/stiff" "S9-01" --pairs "$dir/soft" "$dir/stiff" "S9-03"
expect_2 "no --pairs" 2d-mup0.4 "$dir/out" "$dir/soft" "$dir/stiff" "S9-01" "$dir/soft/S9-01-a.seed1.fields.h5"
source "$(dirname "$script")/stiff_against_soft.sh"
for rows in "S9-03" "S9-01 S9-02"; do
  row_files "$dir/soft" $rows > "$dir/stdout" 2> "$dir/stderr"; rc=$?
  [ $rc -eq 2 ] && grep -q "want one" "$dir/stderr" || { echo "FAIL row_files $rows: status $rc"; fail=1; }
done
[ "$(row_files "$dir/stiff" S9-01 S9-02)" = "$dir/stiff/S9-01-a.seed1.fields.h5
$dir/stiff/S9-02-a.seed1.fields.h5" ] || { echo "FAIL row_files: wrong list"; fail=1; }
[ $fail -eq 0 ] && echo "${script##*/} and row_files: ok"
exit $fail
