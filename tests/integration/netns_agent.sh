#!/bin/sh
# SPDX-License-Identifier: MIT
# mpirun's remote agent (plm_rsh_agent) for the namespace hosts of netns_hosts.sh: where ssh
# would log into 198.51.100.<i>, this enters namespace $FLIGHTSIM_NETNS_PREFIX<i> and runs the
# command there with a shell, as sshd would.
# Hosts without a shared file system: with FLIGHTSIM_NETNS_PRIVATE set, host <i> sees the
# folder $FLIGHTSIM_NETNS_DISKS/<i> at that path (a bind mount in the mount namespace that
# `ip netns exec` makes for the command), where the others see their own.
set -eu
while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do shift; done  # ssh options mpirun may add
host=$1
shift
ns="${FLIGHTSIM_NETNS_PREFIX:?}${host##*.}"
if [ -n "${FLIGHTSIM_NETNS_PRIVATE:-}" ]; then
  disk="${FLIGHTSIM_NETNS_DISKS:?}/${host##*.}"
  mkdir -p "$disk" "$FLIGHTSIM_NETNS_PRIVATE"
  exec ip netns exec "$ns" /bin/sh -c 'mount --bind "$1" "$2" && exec /bin/sh -c "$3"' sh "$disk" "$FLIGHTSIM_NETNS_PRIVATE" "$*"
fi
exec ip netns exec "$ns" /bin/sh -c "$*"
