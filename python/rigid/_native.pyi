# The C module python/rigid/_native.c: the per-call hot paths of Pose3D and se3.
from typing import Any, Callable, TypeVar

_F = TypeVar("_F", bound=Callable[..., Any])

def setup(ctype: Any, pose: type, ndarray: type, empty: Callable[..., Any], compose: int, inverse: int,
          compose_point: int, compose_points: int, log: int, exp: int) -> None: ...
def accelerate(name: str, fallback: _F, doc: str) -> _F: ...
