#!/bin/sh
# SPDX-License-Identifier: MIT
# mpirun's remote agent (plm_rsh_agent) for the namespace hosts of netns_hosts.sh: where ssh
# would log into 198.51.100.<i>, this enters namespace $FLIGHTSIM_NETNS_PREFIX<i> and runs the
# command there with a shell, as sshd would.
set -eu
while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do shift; done  # ssh options mpirun may add
host=$1
shift
exec ip netns exec "${FLIGHTSIM_NETNS_PREFIX:?}${host##*.}" /bin/sh -c "$*"
