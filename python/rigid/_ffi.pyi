# The cffi module compiled from include/rigid.h (build_ffi.py): `lib` holds
# every `rigid_*` function and constant of the header, `ffi` the cffi types.
from typing import Any

ffi: Any
lib: Any
