#!/bin/bash
# Run a pvpython script under a private Xvfb display:
#   run_pvpython.sh SCRIPT.py [ARGS...]
# Starts `Xvfb :N +extension GLX -nolisten tcp` on the first free display number N >= 90,
# runs pvpython (ParaView 5.11; Debian ships it in python3-paraview) with DISPLAY=:N, stops
# that Xvfb on any exit, and returns pvpython's exit code.  Exit code 77 (ctest
# SKIP_RETURN_CODE) with a message when pvpython or Xvfb is missing.
# Why not xvfb-run or --force-offscreen-rendering: Debian's pvpython segfaults with the
# latter, and xvfb-run did not give it a usable GLX display; a plain Xvfb does.
set -u

if [ $# -lt 1 ]; then
  echo "usage: $0 SCRIPT.py [ARGS...]" >&2
  exit 2
fi
PVPYTHON=${PVPYTHON:-$(command -v pvpython || true)}
XVFB=${XVFB:-$(command -v Xvfb || true)}
if [ -z "$PVPYTHON" ]; then
  echo "SKIP: pvpython not found (Debian: apt-get install python3-paraview)" >&2
  exit 77
fi
if [ -z "$XVFB" ]; then
  echo "SKIP: Xvfb not found (Debian: apt-get install xvfb)" >&2
  exit 77
fi

xvfb_pid=
cleanup() {
  if [ -n "$xvfb_pid" ]; then
    kill "$xvfb_pid" 2>/dev/null
    wait "$xvfb_pid" 2>/dev/null
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

log=$(mktemp)
trap 'cleanup; rm -f "$log"' EXIT
display=
for n in $(seq 90 190); do
  # a display is taken when its lock file or socket exists
  if [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; then
    continue
  fi
  "$XVFB" ":$n" +extension GLX -nolisten tcp -screen 0 640x480x24 >"$log" 2>&1 &
  xvfb_pid=$!
  # wait until the server has made its socket (or died: another run took the number)
  for _ in $(seq 1 50); do
    if [ -e "/tmp/.X11-unix/X$n" ]; then
      display=":$n"
      break
    fi
    if ! kill -0 "$xvfb_pid" 2>/dev/null; then
      break
    fi
    sleep 0.1
  done
  if [ -n "$display" ]; then
    break
  fi
  kill "$xvfb_pid" 2>/dev/null
  wait "$xvfb_pid" 2>/dev/null
  xvfb_pid=
done
if [ -z "$display" ]; then
  echo "run_pvpython.sh: could not start Xvfb on any display :90..:190" >&2
  cat "$log" >&2
  exit 1
fi

DISPLAY=$display "$PVPYTHON" "$@"
status=$?
exit $status
