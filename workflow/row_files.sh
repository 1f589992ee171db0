# Sourced, not run: row_files DIR ROW... prints each ROW's one fields file in DIR
# (DIR/ROW-*.fields.h5), a line each, and returns 2, naming the row, if a ROW has none
# or more than one. Shared by pair_groups.sh and stiff_against_soft.sh.
row_files() {
  local dir=$1 r found; shift
  for r in "$@"; do
    found=("$dir/$r"-*.fields.h5)
    [ ${#found[@]} -eq 1 ] && [ -f "${found[0]}" ] || { echo "${0##*/}: want one $r fields file in $dir, found: ${found[*]}" >&2; return 2; }
    echo "${found[0]}"
  done
}
