"""cffi builder for rigid._ffi: the C declarations come from include/rigid.h.

The crate is found beside python/ in the repository, or in crate/ inside an
sdist (setup.py copies it there), so that an sdist builds on its own.

The header is the one source of truth. At build time it is run through the C
preprocessor (as C99, without its #include lines and compiler macros, so
`rigid_status` is the int32_t typedef and `RIGID_MUST_USE` is empty); its
integer #defines are kept as `#define NAME ...`, which the compiler fills in.
cffi's API mode then compiles a module that includes the real header, so a
declaration that drifted from the library would not compile.

The extension links librigid.a (built by cargo in setup.py), so the module is
the whole library and the wheel carries no separate shared object.
"""
import os
import re
import subprocess
import sysconfig
from pathlib import Path

from cffi import FFI

HERE = Path(__file__).resolve().parent
# The crate: the repository around python/, or the copy an sdist carries
# in crate/ (setup.py's sdist command puts it there).
ROOT = HERE / "crate" if (HERE / "crate" / "Cargo.toml").is_file() else HERE.parent
HEADER = ROOT / "include" / "rigid.h"


def target_dir() -> Path:
    """Cargo's target directory for the Python build (RIGID_CARGO_TARGET_DIR, else target/)."""
    return Path(os.environ.get("RIGID_CARGO_TARGET_DIR", ROOT / "target"))


def static_library() -> Path:
    return target_dir() / "release" / "librigid.a"


def cdef_source(header: Path = HEADER) -> str:
    """The declarations of `header` in the C subset cffi parses."""
    text = header.read_text(encoding="utf-8")
    body = "\n".join(line for line in text.splitlines() if not line.startswith("#include"))
    cc = (sysconfig.get_config_var("CC") or "cc").split()[0]
    pre = subprocess.run(
        [cc, "-E", "-P", "-std=c99", "-undef", "-x", "c", "-"],
        input=body, capture_output=True, text=True, check=True,
    ).stdout
    defines = re.findall(r"^#define (RIGID_[A-Z0-9_]+) (?:\d+|\(1 << \d+\))\s*$", text, re.M)
    return pre + "\n" + "\n".join(f"#define {name} ..." for name in defines) + "\n"


# By-value helpers for the per-call hot paths of `Pose3D`: a struct returned
# by value needs no separate allocation from Python (ffi.new), which is most
# of the cost of a call. A pose result carries a status other than OK in
# `reserved` (with `ypr_cached` = 0xffffffff, so it is never a valid record).
HELPERS_CDEF = """
typedef struct rigidpy_point { double x; double y; double z; int32_t status; } rigidpy_point;
rigid_pose3d rigidpy_pose3d_value(const rigid_pose3d *p);
rigid_pose3d rigidpy_pose3d_compose(rigid_pose3d a, rigid_pose3d b);
rigid_pose3d rigidpy_pose3d_inverse_compose(rigid_pose3d a, rigid_pose3d b);
rigid_pose3d rigidpy_pose3d_inverse(rigid_pose3d a);
rigidpy_point rigidpy_pose3d_compose_point(rigid_pose3d a, double x, double y, double z);
rigidpy_point rigidpy_pose3d_inverse_compose_point(rigid_pose3d a, double x, double y, double z);
rigid_pose3d rigidpy_se3_exp(double tx, double ty, double tz, double wx, double wy, double wz);
int32_t rigidpy_se3_log(rigid_pose3d a, double *out);
int32_t rigidpy_pose3d_compose_packed(rigid_pose3d a, const double *in, double *out, size_t n);
int32_t rigidpy_pose3d_inverse_compose_packed(rigid_pose3d a, const double *in, double *out, size_t n);
"""

HELPERS_SOURCE = r"""
#include "rigid.h"
typedef struct rigidpy_point { double x; double y; double z; int32_t status; } rigidpy_point;
static rigid_pose3d rigidpy_failed(rigid_status s) {
  rigid_pose3d out = RIGID_POSE3D_IDENTITY;
  out.ypr_cached = 0xffffffffu;
  out.reserved = (uint32_t)s;
  return out;
}
static rigid_pose3d rigidpy_pose3d_value(const rigid_pose3d *p) { return *p; }
static rigid_pose3d rigidpy_pose3d_compose(rigid_pose3d a, rigid_pose3d b) {
  rigid_pose3d out;
  rigid_status s = rigid_pose3d_compose_from(&a, &b, &out);
  return s ? rigidpy_failed(s) : out;
}
static rigid_pose3d rigidpy_pose3d_inverse_compose(rigid_pose3d a, rigid_pose3d b) {
  rigid_pose3d out;
  rigid_status s = rigid_pose3d_inverse_compose_from(&a, &b, &out);
  return s ? rigidpy_failed(s) : out;
}
static rigid_pose3d rigidpy_pose3d_inverse(rigid_pose3d a) {
  rigid_pose3d out;
  rigid_status s = rigid_pose3d_inverse(&a, &out);
  return s ? rigidpy_failed(s) : out;
}
static rigid_pose3d rigidpy_se3_exp(double tx, double ty, double tz, double wx, double wy, double wz) {
  const double xi[6] = {tx, ty, tz, wx, wy, wz};
  rigid_pose3d out;
  rigid_status s = rigid_se3_exp(xi, &out);
  return s ? rigidpy_failed(s) : out;
}
static int32_t rigidpy_se3_log(rigid_pose3d a, double *out) { return rigid_se3_log(&a, out); }
/* n packed (x, y, z) rows: the views the batch functions take, built here
   rather than by an ffi.new per call. */
static int32_t rigidpy_pose3d_compose_packed(rigid_pose3d a, const double *in, double *out, size_t n) {
  const rigid_points src = {in, in + 1, in + 2, 3};
  const rigid_points_mut dst = {out, out + 1, out + 2, 3};
  return rigid_pose3d_compose_points(&a, n, &src, &dst, NULL, NULL);
}
static int32_t rigidpy_pose3d_inverse_compose_packed(rigid_pose3d a, const double *in, double *out, size_t n) {
  const rigid_points src = {in, in + 1, in + 2, 3};
  const rigid_points_mut dst = {out, out + 1, out + 2, 3};
  return rigid_pose3d_inverse_compose_points(&a, n, &src, &dst, NULL, NULL);
}
static rigidpy_point rigidpy_pose3d_compose_point(rigid_pose3d a, double x, double y, double z) {
  rigid_point3d in = {x, y, z}, out = {0.0, 0.0, 0.0};
  rigidpy_point r;
  r.status = rigid_pose3d_compose_point(&a, &in, &out, NULL, NULL, NULL, 0);
  r.x = out.x, r.y = out.y, r.z = out.z;
  return r;
}
static rigidpy_point rigidpy_pose3d_inverse_compose_point(rigid_pose3d a, double x, double y, double z) {
  rigid_point3d in = {x, y, z}, out = {0.0, 0.0, 0.0};
  rigidpy_point r;
  r.status = rigid_pose3d_inverse_compose_point(&a, &in, &out, NULL, NULL, NULL);
  r.x = out.x, r.y = out.y, r.z = out.z;
  return r;
}
"""

ffibuilder = FFI()
ffibuilder.cdef(cdef_source() + HELPERS_CDEF)
ffibuilder.set_source(
    "rigid._ffi",
    HELPERS_SOURCE,
    include_dirs=[str(ROOT / "include")],
    extra_objects=[str(static_library())],
    libraries=["m", "pthread", "dl"],
    extra_compile_args=["-O2"],
    extra_link_args=["-Wl,--gc-sections", "-Wl,--exclude-libs,ALL", "-Wl,--strip-debug"],
)

if __name__ == "__main__":
    print(cdef_source())
