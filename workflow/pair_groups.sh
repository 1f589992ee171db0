# Sourced, not run: pair_groups ARGS... reads the leading groups
#   --pairs SOFT_DIR STIFF_DIR "ROW..."
# of ARGS into the array `pairs`, as rigid_limit.py's --pair SOFT=STIFF words (each ROW is
# SOFT_DIR/ROW-*.fields.h5 = STIFF_DIR/ROW-*.fields.h5: one group per seed, or per row whose
# two runs live in other presets), and the rest into the array `others`. It returns 2 with a
# message naming the calling script if a group is short of its three words, there is no
# group, or a row has no fields file (or two) in either folder (row_files). Shared by
# rigid_limit_family.sh and rigid_inputs.sh, so that both read one family's pairing alike.
source "$(dirname "${BASH_SOURCE[0]}")/row_files.sh"
pair_groups() {
  pairs=() others=()
  local soft stiff rows r soft_file stiff_file
  [ $# -gt 0 ] && [ "$1" = --pairs ] || { echo "${0##*/}: the runs must start with a --pairs SOFT_DIR STIFF_DIR \"ROW...\" group" >&2; return 2; }
  while [ $# -gt 0 ] && [ "$1" = --pairs ]; do
    [ $# -ge 4 ] || { echo "${0##*/}: a --pairs group needs SOFT_DIR STIFF_DIR \"ROW...\"" >&2; return 2; }
    soft=$2 stiff=$3 rows=$4
    shift 4
    for r in $rows; do
      soft_file=$(row_files "$soft" "$r") || return 2
      stiff_file=$(row_files "$stiff" "$r") || return 2
      pairs+=(--pair "$soft_file=$stiff_file")
    done
  done
  others=("$@")
  local f
  for f in "${others[@]}"; do [ -f "$f" ] || { echo "${0##*/}: no such fields file: $f" >&2; return 2; }; done
}
