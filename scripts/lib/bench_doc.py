"""What the solver benchmark scripts share when they write their tables
(scripts/pose_graph_bench.sh, scripts/ba_bench.sh): the line that says who
wrote a table, when, where and against which BLAS, and the rewrite of a
document's section between `<!-- begin NAME -->` and `<!-- end NAME -->`."""
import datetime
import platform
import subprocess
from pathlib import Path


def blas_name(fields):
    """The BLAS of a results file's `blas PATH [PACKAGE]` line, for the text."""
    if len(fields) > 2:
        return f"`{fields[1]}` ({fields[2]})"
    return f"`{fields[1]}`" if len(fields) > 1 else "unknown"


def stamp(command: str, blas: str) -> str:
    """"Written by `command` on DATE, commit C, MACHINE (CPU), N cores." and
    the BLAS Ceres's CHOLMOD binds dgemm to."""
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    cores = subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()
    return (f"Written by `{command}` on {datetime.date.today().isoformat()}, commit `{rev}`, "
            f"{platform.machine()} ({cpu}), {cores} cores. Ceres's CHOLMOD binds `dgemm_` to {blas}.")


def replace_section(doc: Path, name: str, body: str) -> None:
    """`doc` with its section NAME replaced by `body`."""
    text = doc.read_text()
    head, rest = text.split(f"<!-- begin {name} -->", 1)
    _, tail = rest.split(f"<!-- end {name} -->", 1)
    doc.write_text(f"{head}<!-- begin {name} -->\n{body}\n<!-- end {name} -->{tail}")
    print(f"wrote {doc}")
