#!/usr/bin/env bash
# Installs every Debian 12 package the build, the tests and the main job need.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake pkg-config ccache \
  qt6-base-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools libqt6opengl6-dev qt6-charts-dev libgl-dev \
  libvtk9-dev libpcl-dev libopencv-dev libeigen3-dev libtorch-dev libcurl4-openssl-dev \
  libbullet-dev libbullet-extras-dev liburdfdom-dev nlohmann-json3-dev cppzmq-dev libzmq3-dev python3-zmq \
  libegl-dev libegl-mesa0 libgl1-mesa-dri xvfb xauth python3 fonts-wqy-microhei qt6-translations-l10n libqt6svg6 >/dev/null
