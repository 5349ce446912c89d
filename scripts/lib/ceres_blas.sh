# ceres_blas PROGRAM ARGS...: prints `blas PATH PACKAGE`, the library the
# dynamic linker binds Ceres's CHOLMOD's dgemm_ to when PROGRAM ARGS runs a
# Ceres solve large enough to call it (LD_DEBUG=bindings), and its Debian
# package; `blas unknown` when none is seen.
ceres_blas() {
  local blas pkg
  blas=$(LD_DEBUG=bindings "$@" 2>&1 > /dev/null |
    sed -n "s/.*binding file [^ ]* \[0\] to \([^ ]*\) \[0\]: normal symbol \`dgemm_'.*/\1/p" | sort -u | head -1)
  pkg=$( [ -n "$blas" ] && dpkg -S "$(readlink -f "$blas")" 2> /dev/null | cut -d: -f1 || true)
  echo "blas ${blas:-unknown} ${pkg:-}"
}
