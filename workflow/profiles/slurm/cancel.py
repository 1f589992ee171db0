#!/usr/bin/python3
"""snakemake --cluster-cancel command: cancels the latest SLURM job of each chain given (submit.py's ids)."""

import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import slurm_common as sc  # noqa: E402


def main(argv):
    ids = []
    for first in argv[1:]:
        chain = sc.load_chain(first)
        ids.append(chain["jobs"][-1] if chain else first)
    if ids:
        subprocess.run(["scancel"] + ids)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
