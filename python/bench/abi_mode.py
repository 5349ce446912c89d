"""One C call through cffi's API mode (the package's compiled module) and
through its ABI mode (`ffi.dlopen` of librigid.so: what maturin's cffi
bindings generate), same declarations, same arguments.

    python python/bench/abi_mode.py build/release/stage/librigid.so
"""
import sys
import timeit
from pathlib import Path

from cffi import FFI

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import build_ffi  # noqa: E402

sys.path.pop(0)
import rigid  # noqa: E402
from rigid._ffi import ffi, lib  # noqa: E402


def poses(f, library):
    a, b, out = f.new("rigid_pose3d *"), f.new("rigid_pose3d *"), f.new("rigid_pose3d *")
    xi = f.new("double[6]", [0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
    library.rigid_se3_exp(xi, a)
    library.rigid_se3_exp(xi, b)
    return a, b, out


def main():
    abi = FFI()
    # The integer #defines are left out: ABI mode cannot ask the compiler.
    abi.cdef(build_ffi.cdef_source().replace("#define", "//"))
    dlopened = abi.dlopen(sys.argv[1])
    n = 200_000
    for name, f, library in [("API mode (rigid._ffi)", ffi, lib), ("ABI mode (ffi.dlopen)", abi, dlopened)]:
        a, b, out = poses(f, library)
        call = library.rigid_pose3d_compose_from
        t = min(timeit.repeat(lambda: call(a, b, out), number=n, repeat=7)) / n
        print(f"{name}: rigid_pose3d_compose_from {t * 1e9:.0f} ns")
    x, y = rigid.Pose3D(1, 2, 3, 0.1, 0.2, 0.3), rigid.Pose3D(0, 0, 1, 0.3, 0.2, 0.1)
    t = min(timeit.repeat(lambda: x + y, number=n, repeat=7)) / n
    print(f"Pose3D a + b (a by-value helper compiled into the API-mode module): {t * 1e9:.0f} ns")


if __name__ == "__main__":
    main()
