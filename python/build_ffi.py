"""cffi builder for rigid._ffi: the C declarations come from include/rigid.h.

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
ROOT = HERE.parent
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


ffibuilder = FFI()
ffibuilder.cdef(cdef_source())
ffibuilder.set_source(
    "rigid._ffi",
    '#include "rigid.h"',
    include_dirs=[str(ROOT / "include")],
    extra_objects=[str(static_library())],
    libraries=["m", "pthread", "dl"],
    extra_compile_args=["-O2"],
    extra_link_args=["-Wl,--gc-sections", "-Wl,--exclude-libs,ALL", "-Wl,--strip-debug"],
)

if __name__ == "__main__":
    print(cdef_source())
