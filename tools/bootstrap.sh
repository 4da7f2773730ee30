#!/bin/sh
# Idempotent dependency bootstrap: every make target that needs a tool calls
# this first. Package list and pinned versions live in tools/versions.env.
# `bootstrap.sh pil`: the cross toolchain and qemu of make pil instead (not
# needed by make check, so not installed with the rest).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
. "$here/versions.env"
packages=$DEBIAN_PACKAGES
if [ "${1:-}" = pil ]; then
  packages=$PIL_PACKAGES
fi
stamp="${BOOTSTRAP_STAMP:-/var/tmp/skidproof-bootstrap.$(echo "$packages" | cksum | cut -d' ' -f1)}"
if [ -f "$stamp" ]; then
  exit 0
fi
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "bootstrap: installing$missing" >&2
  SUDO=""
  [ "$(id -u)" = 0 ] || SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  # Another apt (unattended upgrades, a second bootstrap) may hold the locks:
  # wait for them, bounded, rather than fail at once. apt-get install waits
  # on the dpkg lock by itself (DPkg::Lock::Timeout); apt-get update does not
  # wait on the lists lock (apt 2.6), so it is retried.
  wait_s=${BOOTSTRAP_LOCK_WAIT_S:-600}
  waited=0
  until $SUDO apt-get update -qq >&2; do
    if [ "$waited" -ge "$wait_s" ]; then
      echo "bootstrap: apt-get update still failing after ${wait_s} s (BOOTSTRAP_LOCK_WAIT_S)" >&2
      exit 1
    fi
    echo "bootstrap: apt-get update failed (another apt holding the lists lock?); retrying in 10 s" >&2
    sleep 10
    waited=$((waited + 10))
  done
  # shellcheck disable=SC2086
  $SUDO apt-get -o DPkg::Lock::Timeout="$wait_s" install -y -qq --no-install-recommends $missing >&2
fi
touch "$stamp" 2>/dev/null || true
