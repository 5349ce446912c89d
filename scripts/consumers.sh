#!/usr/bin/env bash
# Builds and runs tests/consumer/main.c against rigid each way a user takes
# it: find_package after `cmake --install` (prefix /usr, libdir
# lib/x86_64-linux-gnu, under a DESTDIR), pkg-config (shared and --static),
# add_subdirectory and FetchContent from this clone. Prints one line per way.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/packages.sh
ensure_packages cmake gcc pkg-config git
root="$PWD/build/consumers"
rm -rf "$root"
mkdir -p "$root"
target="$PWD/target"
libdir=lib/x86_64-linux-gnu
run() { # name, command...
  local name=$1
  shift
  if out=$("$@" 2>&1); then echo "ok    $name: $(echo "$out" | tail -1)"; else echo "FAIL  $name"; echo "$out"; exit 1; fi
}

cmake -S . -B "$root/lib" -DCMAKE_BUILD_TYPE=Release -DRIGID_BUILD_TESTS=OFF -DCMAKE_INSTALL_PREFIX=/usr \
  -DCMAKE_INSTALL_LIBDIR=$libdir -DRIGID_CARGO_TARGET_DIR="$target" > /dev/null
cmake --build "$root/lib" -j "$(nproc)" > /dev/null
DESTDIR="$root/dest" cmake --install "$root/lib" --strip > /dev/null
prefix="$root/dest/usr"
# The three names of the shared library are installed (and listed), stripped.
for f in librigid.so.0.1.0 librigid.so.0.1 librigid.so librigid.a; do
  grep -q "/$libdir/$f\$" "$root/lib/install_manifest.txt" || { echo "FAIL  $f not in install_manifest.txt"; exit 1; }
done
[ -L "$prefix/$libdir/librigid.so" ] && [ -L "$prefix/$libdir/librigid.so.0.1" ] || { echo "FAIL  links"; exit 1; }
for f in librigid.so.0.1.0 librigid.a; do
  if readelf -S "$prefix/$libdir/$f" | grep -q '\.debug_'; then echo "FAIL  $f has debug info after --strip"; exit 1; fi
done
echo "ok    cmake --install --strip: librigid.so $(stat -c %s "$prefix/$libdir/librigid.so.0.1.0") B, librigid.a $(stat -c %s "$prefix/$libdir/librigid.a") B"

# find_package: the shared and the static library.
cmake -S tests/consumer -B "$root/package" -DCMAKE_PREFIX_PATH="$prefix" > /dev/null
cmake --build "$root/package" > /dev/null
run "find_package rigid::rigid" env LD_LIBRARY_PATH="$prefix/$libdir" "$root/package/consumer_shared"
run "find_package rigid::static" "$root/package/consumer_static"

# pkg-config, shared and --static.
export PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig"
# shellcheck disable=SC2046
gcc -std=c99 -o "$root/pc_shared" tests/consumer/main.c $(pkg-config --cflags --libs rigid)
run "pkg-config --libs rigid" env LD_LIBRARY_PATH="$prefix/$libdir" "$root/pc_shared"
# --static: librigid.a (-Bstatic for it alone) and its private libraries.
libs=$(pkg-config --libs --static rigid)
# shellcheck disable=SC2046,SC2086
gcc -std=c99 -o "$root/pc_static" tests/consumer/main.c $(pkg-config --cflags rigid) \
  ${libs/-lrigid/-Wl,-Bstatic -lrigid -Wl,-Bdynamic}
if ldd "$root/pc_static" | grep -q librigid; then echo "FAIL  pkg-config --static: linked librigid.so"; exit 1; fi
run "pkg-config --static rigid" "$root/pc_static"
echo "      static consumer: $(stat -c %s "$root/pc_static") B"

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
