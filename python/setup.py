"""Builds librigid.a with cargo, then the cffi extension that links it (build_ffi.py)."""
import os
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_ext import build_ext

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


def cargo_version() -> str:
    """The crate's version (Cargo.toml's `version`, the project's one source)."""
    import re

    text = (build_ffi.ROOT / "Cargo.toml").read_text(encoding="utf-8")
    return re.search(r'^version = "([^"]+)"', text, re.M).group(1)


setup(version=cargo_version(), cffi_modules=["build_ffi.py:ffibuilder"], cmdclass={"build_ext": CargoBuildExt})
