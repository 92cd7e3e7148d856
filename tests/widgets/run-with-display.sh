#!/bin/sh
# Runs a GUI test program on the current X display, or under a private Xvfb
# when there is none (QT_QPA_PLATFORM=offscreen cannot host a QOpenGLWidget).
if [ -n "$DISPLAY" ]; then
  if ! command -v xdpyinfo >/dev/null 2>&1 || xdpyinfo >/dev/null 2>&1; then
    exec "$@"
  fi
fi
# -n from the PID: parallel ctest jobs do not race for the same display number.
exec xvfb-run -a -n $((100 + $$ % 800)) -s "-screen 0 1600x1000x24" "$@"
