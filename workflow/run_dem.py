#!/usr/bin/python3
"""One DEM run of the campaign, resumable: the job that workflow/Snakefile runs per case.

    run_dem.py --prefix runs/P/NAME.seed1 [--keep-checkpoint results/P/checkpoints/NAME.seed1.ckpt.h5]
               [--threads N] [--dem-run PATH] [--seconds-per-step S] -- DEM-RUN ARGS (case, --seed, --set)

- Finished already (PREFIX.run.h5 says finished): nothing to do.
- A checkpoint PREFIX.ckpt.h5, or else the kept copy under results/ (a run
  started on another machine, committed from there), is continued with
  `dem-run --restart`; otherwise the run starts.
- While it runs, every new checkpoint is copied (hard link when it can) to
  --keep-checkpoint, so whatever stops the run, its latest checkpoint is in
  results/; the copy is removed when the run finishes.
- One process per run: an flock on PREFIX.job.lock (dem-run holds its own PREFIX.lock). A second job of the same run
  (a campaign restarted while an orphaned job of the killed one still runs)
  waits for the first, then finds the run finished or continues its checkpoint.
- Time limits: under SLURM (SLURM_JOB_ID) the job's time left (squeue %L),
  and anywhere GR_TIME_BUDGET (seconds) and GR_MAX_STEPS_PER_JOB (steps),
  bound the steps of this job: dem-run runs in --max-steps chunks sized from the measured speed,
  and when the next chunk would not fit, the job stops with exit 75 leaving the
  checkpoint (under SLURM it also writes $GR_RESUBMIT_DIR/$SLURM_JOB_ID.resubmit,
  which tells workflow/profiles/slurm/status.py to resubmit the job).
- SIGTERM or SIGINT (snakemake's shutdown, scancel, Ctrl-C) is passed on to
  dem-run, which is waited for before this job exits: a dem-run left running
  would write PREFIX.run.h5 again after snakemake removed the failed job's
  output, and the next campaign would take the unfinished run for a finished
  one. (stale_run_file() finds such a file left by an older version.)
- A checkpoint that this dem-run refuses (an unknown format of another
  version, or another case or seed) stops the job with a message saying what
  to do; it is never deleted or overwritten.

Exit codes: 0 finished; 75 stopped at the time limit (continue by running
again); otherwise dem-run's (README, "Exit codes").
"""

import argparse
import errno
import fcntl
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

EXIT_RESUBMIT = 75
MIN_CHUNK_SECONDS = 20          # a chunk shorter than this is not started
SAFETY = 0.85                   # fraction of the time left that chunks may use


LOG_FILE = None  # PREFIX.log once known: dem-run's output and these messages, appended over every job


def log(msg):
    print("run_dem: " + msg, file=sys.stderr, flush=True)
    if LOG_FILE is not None:
        try:
            with open(LOG_FILE, "a") as fh:
                fh.write("run_dem: %s\n" % msg)
        except OSError:
            pass


def run_finished(path):
    try:
        import h5py
        with h5py.File(path, "r") as f:
            return "run" in f and bool(f["run"].attrs.get("finished", 0))
    except (OSError, KeyError):
        return False


def stale_run_file(prefix):
    """PREFIX.run.h5 if it is an unfinished run file that no job is writing (its job lock is free), else None.

    Such a file is left when dem-run outlived the job that snakemake stopped;
    snakemake would count it as the rule's output and never continue the run.
    It only mirrors the checkpoint (dem-run rewrites it at every checkpoint),
    so setting it aside loses nothing."""
    run_file = Path(str(prefix) + ".run.h5")
    if not run_file.exists() or run_finished(run_file):
        return None
    try:
        with open(str(prefix) + ".job.lock", "a+") as fh:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)  # released when fh closes
    except OSError:
        return None  # a job holds it: the run is going on
    return run_file


def stop_child(child, signum, grace=60.0):
    """Pass signum on to the running dem-run and reap it (SIGKILL after grace seconds).

    Called from a signal handler while the main thread waits in Popen.wait(),
    so it reaps with os.waitpid itself (Popen's own wait would take a lock the
    interrupted wait holds)."""
    if child is None:
        return
    try:
        os.kill(child.pid, signum)
    except ProcessLookupError:
        return
    end = time.monotonic() + grace
    while True:
        try:
            pid, _ = os.waitpid(child.pid, os.WNOHANG)
        except ChildProcessError:
            return
        if pid != 0:
            return
        if time.monotonic() > end:
            os.kill(child.pid, signal.SIGKILL)
            end = float("inf")
        time.sleep(0.05)


def checkpoint_info(path):
    """(format, version, step) of a checkpoint, or None if unreadable."""
    try:
        import h5py
        with h5py.File(path, "r") as f:
            step = None
            try:
                step = int(f["scalars/integers"][4])
            except Exception:  # noqa: BLE001 (an unknown layout: the format says why)
                pass
            v = f.attrs.get("version", b"?")
            return int(f.attrs.get("format", -1)), v.decode() if isinstance(v, bytes) else str(v), step
    except OSError:
        return None


def parse_slurm_time(text):
    """Seconds of a SLURM time string ([D-]HH:MM:SS, MM:SS, ...), None for UNLIMITED/INVALID."""
    text = text.strip()
    if not text or text.upper() in ("UNLIMITED", "INVALID", "NOT_SET"):
        return None
    days = 0
    if "-" in text:
        d, text = text.split("-", 1)
        days = int(d)
    parts = [int(p) for p in text.split(":")]
    while len(parts) < 3:
        parts.insert(0, 0)
    h, m, s = parts[-3:]
    return ((days * 24 + h) * 60 + m) * 60 + s


def deadline_from_environment():
    """Monotonic deadline of this job (None: no limit) and the cap on its steps (None: none)."""
    deadline, cap = None, None
    now = time.monotonic()
    budget = os.environ.get("GR_TIME_BUDGET")
    if budget:
        deadline = now + float(budget)
    job = os.environ.get("SLURM_JOB_ID")
    if job:
        try:
            left = subprocess.run(["squeue", "-h", "-j", job, "-o", "%L"], capture_output=True, text=True,
                                  timeout=60).stdout
            secs = parse_slurm_time(left.splitlines()[0]) if left.strip() else None
        except (OSError, subprocess.SubprocessError, ValueError):
            secs = None
        if secs is not None:
            # Leave a margin for writing the last checkpoint and the run file.
            margin = max(60.0, 0.05 * secs)
            d = now + secs - margin
            deadline = d if deadline is None else min(deadline, d)
    c = os.environ.get("GR_MAX_STEPS_PER_JOB")
    if c and int(c) > 0:
        cap = int(c)
    return deadline, cap


class CheckpointKeeper(threading.Thread):
    """Copies PREFIX.ckpt.h5 to the kept path whenever dem-run has written a new one."""

    def __init__(self, source, target, interval=5.0):
        super().__init__(daemon=True)
        self.source, self.target, self.interval = Path(source), Path(target), interval
        self.seen = None
        self.stop_event = threading.Event()
        self.lock = threading.Lock()

    def sync(self):
        with self.lock:
            try:
                st = self.source.stat()
            except FileNotFoundError:
                return
            key = (st.st_ino, st.st_mtime_ns, st.st_size)
            if key == self.seen:
                return
            self.target.parent.mkdir(parents=True, exist_ok=True)
            tmp = self.target.with_name(self.target.name + ".part")
            try:
                tmp.unlink()
            except FileNotFoundError:
                pass
            try:
                os.link(self.source, tmp)          # dem-run renames a new file over the old: the link stays valid
            except OSError:
                shutil.copy2(self.source, tmp)
            os.replace(tmp, self.target)
            self.seen = key

    def run(self):
        while not self.stop_event.wait(self.interval):
            try:
                self.sync()
            except OSError as e:
                log("could not keep the checkpoint: %s" % e)

    def stop(self):
        self.stop_event.set()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--prefix", required=True)
    ap.add_argument("--keep-checkpoint")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--dem-run", default=str(Path(__file__).resolve().parent.parent / "build" / "dem" / "dem-run"))
    ap.add_argument("--seconds-per-step", type=float, default=0.0,
                    help="estimated wall seconds per step (sizes the first chunk under a time limit)")
    ap.add_argument("--log-interval", type=float, default=10.0)
    ap.add_argument("dem_args", nargs=argparse.REMAINDER)
    a = ap.parse_args(argv)
    dem_args = a.dem_args[1:] if a.dem_args[:1] == ["--"] else a.dem_args
    prefix = Path(a.prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    run_file = Path(str(prefix) + ".run.h5")
    ckpt = Path(str(prefix) + ".ckpt.h5")
    ckpt_prev = Path(str(prefix) + ".ckpt.prev.h5")  # dem-run keeps the previous one and falls back to it
    keep = Path(a.keep_checkpoint) if a.keep_checkpoint else None
    global LOG_FILE
    LOG_FILE = str(prefix) + ".log"

    lock_fh = open(str(prefix) + ".job.lock", "a+")
    try:
        fcntl.flock(lock_fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as e:
        if e.errno not in (errno.EAGAIN, errno.EACCES):
            raise
        log("%s: another job of this run is still running; waiting for it" % prefix)
        fcntl.flock(lock_fh, fcntl.LOCK_EX)
    lock_fh.seek(0)
    lock_fh.truncate()
    lock_fh.write("%d %s\n" % (os.getpid(), os.uname().nodename))
    lock_fh.flush()

    if run_finished(run_file):
        log("%s: finished already" % run_file)
        if keep is not None and keep.exists():
            keep.unlink()
        return 0

    if not ckpt.exists() and keep is not None and keep.exists():
        log("continuing from the kept checkpoint %s" % keep)
        tmp = ckpt.with_name(ckpt.name + ".part")
        shutil.copy2(keep, tmp)
        os.replace(tmp, ckpt)

    keeper = None
    if keep is not None:
        keeper = CheckpointKeeper(ckpt, keep)
        keeper.seen = None
        keeper.start()

    running = {"child": None}

    def on_term(signum, frame):  # SLURM's time limit, scancel, Ctrl-C: keep the latest checkpoint
        stop_child(running["child"], signum)
        if keeper is not None:
            try:
                keeper.sync()
            except OSError:
                pass
        log("stopped by signal %d; the checkpoint is kept" % signum)
        os._exit(128 + signum)

    signal.signal(signal.SIGTERM, on_term)
    signal.signal(signal.SIGINT, on_term)

    deadline, cap = deadline_from_environment()
    estimate_sps = a.seconds_per_step if a.seconds_per_step > 0 else None
    measured_sps = None
    steps_this_job = 0
    rc = 0
    finished = False
    base = [a.dem_run] + dem_args + ["-o", str(prefix), "--threads", str(a.threads),
                                     "--log-interval", str(a.log_interval)]
    while True:
        args = list(base)
        restart = ckpt.exists() or ckpt_prev.exists()
        if restart:
            args.append("--restart")
        else:
            # Nothing to continue: files of an attempt that died before its
            # first checkpoint are replaced (dem-run refuses them otherwise).
            args.append("--overwrite")
        chunk = None
        if deadline is not None or cap is not None:
            chunk = float("inf")
            if cap is not None:
                chunk = min(chunk, cap - steps_this_job)
            if deadline is not None:
                left = deadline - time.monotonic()
                # The slower of the measured speed (the last chunk's) and the cost model's
                # (production) estimate: a chunk measured in the dilute start of the compaction
                # runs faster than production will.
                sps = max(x for x in (measured_sps, estimate_sps, 0.0) if x is not None)
                if left < MIN_CHUNK_SECONDS:
                    chunk = 0
                elif sps > 0:
                    # A quarter of the time left at a time, so the speed is measured again
                    # before the last chunk; the whole of it only when little is left.
                    budget = SAFETY * left if left < 4 * MIN_CHUNK_SECONDS else 0.25 * left
                    chunk = min(chunk, max(1, int(budget / sps)))
                else:
                    chunk = min(chunk, 2000)  # unknown speed: a short first chunk measures it
            chunk = int(chunk)
            if chunk < 1:
                break
            args += ["--max-steps", str(chunk)]
        info = checkpoint_info(ckpt) if restart else None
        with open(str(prefix) + ".log", "a") as lf:
            lf.write("== run_dem %s: %s%s%s\n" % (
                time.strftime("%Y-%m-%dT%H:%M:%S"), "restart from step %s" % (info[2] if info else "?") if restart
                else "start", "" if chunk is None else ", at most %d steps" % chunk,
                " (SLURM job %s)" % os.environ["SLURM_JOB_ID"] if "SLURM_JOB_ID" in os.environ else ""))
            lf.write("== " + " ".join(args) + "\n")
            lf.flush()
            t0 = time.monotonic()
            p = subprocess.Popen(args, stdout=lf, stderr=lf)
            running["child"] = p
            rc = p.wait()
            running["child"] = None
            if rc < 0:
                rc = 128 - rc  # killed by a signal: the shell's convention
            elapsed = time.monotonic() - t0
        if rc != 0:
            break
        if run_finished(run_file):
            finished = True
            break
        if chunk is not None and chunk > 0 and elapsed > 0:
            measured_sps = elapsed / chunk
        steps_this_job += chunk or 0

    if keeper is not None:
        keeper.stop()
        keeper.join()
    if finished:
        if keep is not None and keep.exists():
            keep.unlink()
        fp = ""
        try:
            text = open(str(prefix) + ".log").read()
            fps = re.findall(r"^fingerprint: ([0-9a-f]+)$", text, re.M)
            fp = fps[-1] if fps else ""
        except OSError:
            pass
        log("%s finished, fingerprint %s" % (prefix, fp))
        return 0
    if keeper is not None:
        keeper.sync()
    if rc == 0:
        info = checkpoint_info(ckpt)
        log("%s: stopped at step %s to fit the job's time limit; run again to continue (checkpoint %s%s)"
            % (prefix, info[2] if info else "?", ckpt, ", kept as %s" % keep if keep else ""))
        marker_dir = os.environ.get("GR_RESUBMIT_DIR")
        job = os.environ.get("SLURM_JOB_ID")
        if marker_dir and job:
            Path(marker_dir).mkdir(parents=True, exist_ok=True)
            with open(Path(marker_dir) / (job + ".resubmit"), "w") as fh:
                json.dump({"prefix": str(prefix), "step": info[2] if info else None}, fh)
        return EXIT_RESUBMIT
    # A failure. A refused checkpoint says so in dem-run's message, which names the checkpoint.
    tail = ""
    try:
        tail = open(str(prefix) + ".log").read()[-3000:]
    except OSError:
        pass
    if ckpt.exists() and str(ckpt) in tail and rc in (2, 4):
        info = checkpoint_info(ckpt)
        log("%s: this dem-run refused the checkpoint (exit %d; see %s.log). It was written by dem-run %s "
            "(checkpoint format %s). Continue it with that version of dem-run, or delete %s%s to start "
            "the run over." % (prefix, rc, prefix, info[1] if info else "?", info[0] if info else "?", ckpt,
                               " and %s" % keep if keep else ""))
    else:
        log("%s: dem-run failed with exit %d; see %s.log" % (prefix, rc, prefix))
    return rc


if __name__ == "__main__":
    sys.exit(main())
