#!/usr/bin/env bash
# Builds and runs tests/consumer/main.c against rigid each way a user takes
# it, and checks what is installed. Prints one line per row:
#   - cmake --install --strip (prefix /usr, libdir lib/x86_64-linux-gnu, under
#     a DESTDIR): the manifest, the links, no debug info, no build paths;
#   - nm: both libraries export rigid_* alone, the .so's versioned RIGID_<M>.<m>;
#   - find_package (rigid::rigid, rigid::static) and pkg-config (shared and
#     --static) against that install, and against the two .deb packages made
#     by CPack (librigid0, librigid-dev), unpacked with dpkg-deb -x;
#   - add_subdirectory and FetchContent from this clone.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake gcc pkg-config git binutils dpkg-dev
root="$PWD/build/consumers"
rm -rf "$root"
mkdir -p "$root"
target="$PWD/target"
libdir=lib/x86_64-linux-gnu
fail() { echo "FAIL  $*"; exit 1; }
run() { # name, command...
  local name=$1
  shift
  if out=$("$@" 2>&1); then echo "ok    $name: $(echo "$out" | tail -1)"; else echo "FAIL  $name"; echo "$out"; exit 1; fi
}
source scripts/lib/version.sh
version=$(rigid_version)
soname="librigid.so.${version%.*}"
node="RIGID_${version%.*}"

cmake -S . -B "$root/lib" -DCMAKE_BUILD_TYPE=Release -DRIGID_BUILD_TESTS=OFF -DCMAKE_INSTALL_PREFIX=/usr \
  -DCMAKE_INSTALL_LIBDIR=$libdir -DRIGID_CARGO_TARGET_DIR="$target" > /dev/null
cmake --build "$root/lib" -j "$(nproc)" > /dev/null
DESTDIR="$root/dest" cmake --install "$root/lib" --strip > /dev/null
(cd "$root/lib" && cpack -G DEB > /dev/null 2>&1)

# What is installed: names, links, no debug info, no build paths.
check_installed() { # prefix, label
  local lib="$1/$libdir" f
  for f in "librigid.so.$version" "$soname" librigid.so librigid.a include/rigid.h include/rigid.hpp include/rigid_mrpt.hpp pkgconfig/rigid.pc \
           cmake/rigid/rigidConfig.cmake cmake/rigid/rigidConfigVersion.cmake; do
    case $f in include/*) f="$1/$f" ;; *) f="$lib/$f" ;; esac
    [ -e "$f" ] || fail "$2: $f missing"
  done
  [ "$(readlink "$lib/librigid.so")" = "$soname" ] && [ "$(readlink "$lib/$soname")" = "librigid.so.$version" ] \
    || fail "$2: links"
  for f in "librigid.so.$version" librigid.a; do
    if readelf -S "$lib/$f" | grep -q '\.debug_'; then fail "$2: $f has debug info"; fi
    if strings "$lib/$f" | grep -qF -e "$PWD" -e "$HOME/"; then fail "$2: $f names a build path"; fi
  done
  # nm: the exports are rigid_* alone (the version node aside); the static
  # library defines no compiler-runtime symbol (__muldc3, …) globally.
  local other
  other=$(nm -D --defined-only "$lib/librigid.so.$version" | awk '$3 !~ /^rigid_/ && $3 != "'"$node"'"')
  [ -z "$other" ] || fail "$2: librigid.so exports $other"
  other=$(nm -g --defined-only "$lib/librigid.a" | awk 'NF == 3 && $3 !~ /^rigid_/')
  [ -z "$other" ] || fail "$2: librigid.a defines $(echo "$other" | head -3)"
  local n unversioned
  n=$(nm -D --defined-only "$lib/librigid.so.$version" | grep -c ' rigid_')
  unversioned=$(objdump -T "$lib/librigid.so.$version" | awk '/ rigid_/ && $(NF-1) != "'"$node"'"' | head -3)
  [ -z "$unversioned" ] || fail "$2: not in $node: $unversioned"
  echo "ok    $2: $n exports, rigid_* alone, versioned $node; no debug info, no build path;" \
       "librigid.so.$version $(stat -c %s "$lib/librigid.so.$version") B, librigid.a $(stat -c %s "$lib/librigid.a") B"
}

# find_package and pkg-config against an installed prefix.
consume_installed() { # prefix, label
  local prefix=$1 label=$2 dir="$root/$2"
  cmake -S tests/consumer -B "$dir" -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
  cmake --build "$dir" > /dev/null
  run "$label find_package rigid::rigid" env LD_LIBRARY_PATH="$prefix/$libdir" "$dir/consumer_shared"
  ! ldd "$dir/consumer_static" | grep -q librigid || fail "$label rigid::static linked librigid.so"
  run "$label find_package rigid::static" "$dir/consumer_static"
  local pc="$prefix/$libdir/pkgconfig" libs
  # shellcheck disable=SC2046
  gcc -std=c99 -o "$dir/pc_shared" tests/consumer/main.c $(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs rigid)
  run "$label pkg-config --libs rigid" env LD_LIBRARY_PATH="$prefix/$libdir" "$dir/pc_shared"
  # --static: librigid.a (-Bstatic for it alone) and its private libraries.
  libs=$(PKG_CONFIG_PATH="$pc" pkg-config --libs --static rigid)
  # shellcheck disable=SC2046,SC2086
  gcc -std=c99 -o "$dir/pc_static" tests/consumer/main.c $(PKG_CONFIG_PATH="$pc" pkg-config --cflags rigid) \
    ${libs/-lrigid/-Wl,-Bstatic -lrigid -Wl,-Bdynamic}
  ! ldd "$dir/pc_static" | grep -q librigid || fail "$label pkg-config --static: linked librigid.so"
  run "$label pkg-config --static rigid" "$dir/pc_static"
  echo "      $label static consumer: $(stat -c %s "$dir/pc_static") B"
}

for f in "librigid.so.$version" "$soname" librigid.so librigid.a; do
  grep -q "/$libdir/$f\$" "$root/lib/install_manifest.txt" || fail "$f not in install_manifest.txt"
done
check_installed "$root/dest/usr" "install --strip"
consume_installed "$root/dest/usr" "install"

# The Debian packages: their layout, then unpacked and consumed.
deb_rt="$root/lib/librigid0_${version}_amd64.deb"
deb_dev="$root/lib/librigid-dev_${version}_amd64.deb"
[ "$(dpkg-deb -f "$deb_dev" Depends)" = "librigid0 (= $version)" ] || fail "librigid-dev Depends"
dpkg-deb -c "$deb_rt" | grep -qv -e "/$libdir/librigid.so.$version\$" -e "/$libdir/$soname ->" -e '/$' \
  && fail "librigid0 holds more than the shared library: $(dpkg-deb -c "$deb_rt")"
for d in "$deb_rt" "$deb_dev"; do dpkg-deb -x "$d" "$root/debroot"; done
echo "ok    cpack -G DEB: $(basename "$deb_rt") ($(dpkg-deb -f "$deb_rt" Depends)), $(basename "$deb_dev")"
check_installed "$root/debroot/usr" ".deb"
consume_installed "$root/debroot/usr" "deb"

# add_subdirectory and FetchContent (from this clone's committed HEAD).
cmake -S tests/consumer -B "$root/subdir" -DRIGID_CONSUME=subdirectory -DRIGID_SOURCE="$PWD" \
  -DRIGID_CARGO_TARGET_DIR="$target" > /dev/null
cmake --build "$root/subdir" > /dev/null
run "add_subdirectory rigid::rigid" "$root/subdir/consumer_shared"
run "add_subdirectory rigid::static" "$root/subdir/consumer_static"
cmake -S tests/consumer -B "$root/fetch" -DRIGID_CONSUME=fetchcontent -DRIGID_SOURCE="$PWD" \
  -DRIGID_CARGO_TARGET_DIR="$target" > /dev/null
cmake --build "$root/fetch" > /dev/null
run "FetchContent rigid::rigid" "$root/fetch/consumer_shared"
run "FetchContent rigid::static" "$root/fetch/consumer_static"
