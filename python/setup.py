"""Builds librigid.a with cargo, then the cffi extension that links it (build_ffi.py)."""
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.sdist import sdist

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import build_ffi  # noqa: E402


class CargoBuildExt(build_ext):
    """Runs `cargo build --release --lib` before compiling the extension."""

    def run(self):
        cargo = shutil.which("cargo")
        if cargo is None:
            raise RuntimeError("building rigid needs the Rust toolchain (cargo on PATH)")
        # The flags of the CMake build (CMakeLists.txt): cargo's home kept out
        # of the binaries, and the dependencies' artifacts shared with it.
        home = os.environ.get("CARGO_HOME") or os.path.join(os.path.expanduser("~"), ".cargo")
        subprocess.run(
            [cargo, "build", "--release", "--lib", "--locked",
             "--manifest-path", str(build_ffi.ROOT / "Cargo.toml"),
             "--target-dir", str(build_ffi.target_dir()),
             "--config", f"build.rustflags = ['--remap-path-prefix={home}=cargo']"],
            check=True,
        )
        super().run()


# What cargo needs to build the library, copied into an sdist's crate/.
CRATE_FILES = ["Cargo.toml", "Cargo.lock", "build.rs", "LICENSE", "include/rigid.h", "benches/core.rs"]
CRATE_TREES = ["src"]


class CrateSdist(sdist):
    """An sdist that builds alone: the Rust crate (sources, lock file, header)
    in crate/, where build_ffi.py looks first."""

    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        root = build_ffi.ROOT
        dest = os.path.join(base_dir, "crate")
        for name in CRATE_FILES:
            os.makedirs(os.path.dirname(os.path.join(dest, name)), exist_ok=True)
            shutil.copy2(root / name, os.path.join(dest, name))
        for tree in CRATE_TREES:
            shutil.copytree(root / tree, os.path.join(dest, tree))


def cargo_version() -> str:
    """The crate's version (Cargo.toml's `version`, the project's one source)."""
    import re

    text = (build_ffi.ROOT / "Cargo.toml").read_text(encoding="utf-8")
    return re.search(r'^version = "([^"]+)"', text, re.M).group(1)


# The C hot paths of Pose3D and se3 (rigid/_native.c): rigid.h's types only,
# rigid's functions are the cffi module's.
NATIVE = Extension("rigid._native", ["rigid/_native.c"], include_dirs=[str(build_ffi.ROOT / "include")],
                   extra_compile_args=["-O2", "-std=c99", "-Wall", "-Wextra", "-Werror"])

setup(version=cargo_version(), cffi_modules=["build_ffi.py:ffibuilder"], ext_modules=[NATIVE],
      cmdclass={"build_ext": CargoBuildExt, "sdist": CrateSdist})
