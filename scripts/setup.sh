#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs flightsim's build and run dependencies from Debian 12 packages.
# Idempotent: quiet when everything is present; names any package it cannot get.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build ccache pkg-config git
  # bus: Fast DDS 2.9 and its code generator
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # numerics, parallel, meshing
  libeigen3-dev libopenmpi-dev openmpi-bin libmetis-dev libgmsh-dev gmsh
  # rendering and video (EGL + GLES on Mesa; OpenCV with its FFmpeg backend)
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  # configuration, logging, CLI, compression, tests
  libyaml-cpp-dev libspdlog-dev libcli11-dev libzstd-dev zstd libgtest-dev libgmock-dev
  # the Foxglove bridge: WebSocket (Boost.Beast) and JSON
  libboost-dev nlohmann-json3-dev
  # tools the tests use: headless browser for the live page and the study reports, ffprobe for
  # videos, python for MCAP checks, VTK's readers (those ParaView uses) for the solver's VTU
  chromium ffmpeg python3 python3-vtk9 iproute2 openssl
  # runs over hosts without a shared file system copy the run folder with it (file_system: separate)
  rsync
  # the study reports' figures (flightsim study; studies/report/)
  python3-matplotlib python3-numpy python3-yaml
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
unavailable=()
for p in "${missing[@]}"; do
  apt-cache show "$p" >/dev/null 2>&1 || unavailable+=("$p")
done
if [ ${#unavailable[@]} -gt 0 ]; then
  echo "setup: these packages cannot be found in the configured Debian repositories: ${unavailable[*]}" >&2
  echo "setup: flightsim needs Debian 12 (bookworm) main; check /etc/apt/sources.list" >&2
  exit 1
fi
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done" >&2
