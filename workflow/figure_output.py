"""Writing figures the way every output of the project is written: under a
temporary name beside the target, renamed when complete, so that a killed
script never leaves half a PNG."""
import os
import tempfile


def save_png(fig, path, dpi=130):
    """Saves a matplotlib figure to path (PNG) atomically."""
    out_dir = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".part", dir=out_dir)
    try:
        with os.fdopen(fd, "wb") as fh:
            fig.savefig(fh, format="png", dpi=dpi)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
