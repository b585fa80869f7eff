#!/bin/sh
# Installs the Debian packages cglab needs to build, test and be looked at.
# Run as root on Debian or a derivative.  Usage: tools/debian-deps.sh
set -e
if [ "$(id -u)" -ne 0 ]; then
	echo "tools/debian-deps.sh: run as root (apt-get installs packages)" >&2
	exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends \
	build-essential autoconf automake libtool pkg-config \
	libx11-dev libxext-dev libxtst-dev check \
	libpng-dev libcairo2-dev poppler-utils hershey-fonts-data \
	bubblewrap libseccomp-dev \
	xvfb xauth xfonts-base x11-apps xdotool imagemagick \
	x11-xserver-utils \
	man-db groff-base desktop-file-utils clang valgrind python3 \
	libopencv-imgproc-dev appstream libosmesa6-dev
