"""Rewrites one marked section of docs/python.md with a measured table."""
import datetime
import platform
import subprocess
from pathlib import Path

DOC = Path(__file__).resolve().parents[2] / "docs" / "python.md"


def machine() -> str:
    cpu = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.machine()} ({cpu}), Python {platform.python_version()}"


def commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              cwd=DOC.parent, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def write_section(name: str, command: str, body: str) -> None:
    """Replaces the text between `<!-- begin NAME -->` and `<!-- end NAME -->`."""
    begin, end = f"<!-- begin {name} -->", f"<!-- end {name} -->"
    text = DOC.read_text()
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    stamp = (f"Written by `{command}` on {datetime.date.today().isoformat()}, commit `{commit()}`, "
             f"{machine()}.\n\n")
    DOC.write_text(head + begin + "\n" + stamp + body.rstrip() + "\n" + end + tail)
