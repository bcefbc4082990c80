#!/bin/sh
# SPDX-License-Identifier: MIT
# Stand-in hosts for the multi-host tests (issue 21): network namespaces <prefix>1..<count>,
# each with one veth interface 198.51.100.<i>/24 on a bridge <prefix>br of the root namespace
# (no address there: traffic goes only between the namespaces). Needs root.
#   netns_hosts.sh up PREFIX COUNT | down PREFIX COUNT
set -eu
action=$1 prefix=$2 count=$3
case $action in
  up)
    ip link add "${prefix}br" type bridge
    ip link set "${prefix}br" up
    i=1
    while [ "$i" -le "$count" ]; do
      ip netns add "${prefix}$i"
      ip link add "${prefix}v$i" type veth peer name eth0 netns "${prefix}$i"
      ip link set "${prefix}v$i" master "${prefix}br" up
      ip -n "${prefix}$i" addr add "198.51.100.$i/24" dev eth0
      ip -n "${prefix}$i" link set eth0 up
      ip -n "${prefix}$i" link set lo up
      i=$((i + 1))
    done ;;
  down)
    i=1
    while [ "$i" -le "$count" ]; do
      ip netns pids "${prefix}$i" 2>/dev/null | xargs -r kill -9 2>/dev/null || true
      ip netns del "${prefix}$i" 2>/dev/null || true
      ip link del "${prefix}v$i" 2>/dev/null || true
      i=$((i + 1))
    done
    ip link del "${prefix}br" 2>/dev/null || true ;;
  *) echo "usage: $0 up|down PREFIX COUNT" >&2; exit 2 ;;
esac
