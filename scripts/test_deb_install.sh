#!/usr/bin/env bash
# The .deb in a clean Debian 12: `cpack -G DEB` in BUILD_DIR, a minimal bookworm tree
# (debootstrap --variant=minbase, from the mirror apt is configured with), the package
# installed there with apt (which fetches its Depends), then in a chroot
#   heavesim run /usr/share/heavesim/scenarios/default.yaml
#   python3 /usr/share/heavesim/examples/python/python_controller.py
# Needs root (chroot, mounts) and debootstrap (bash scripts/setup.sh --tests).
#   scripts/test_deb_install.sh [BUILD_DIR]      (default build)
# The pristine tree is kept as a tarball in $HEAVESIM_CI_CACHE (default
# /var/cache/heavesim-ci) and reused only while its recorded checksum, suite, mirror and
# debootstrap version match and it is younger than 7 days; each run unpacks it afresh, so
# the package always meets a clean system. apt's downloaded .debs are kept there too
# (apt checks their hashes against the mirror's index before using one).
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${1:-build}")
cache=${HEAVESIM_CI_CACHE:-/var/cache/heavesim-ci}
suite=bookworm
fail() { echo "test_deb_install: $*" >&2; exit 1; }

[ "$(id -u)" -eq 0 ] || fail "needs root (chroot and mounts); run it as root or with sudo"
command -v debootstrap > /dev/null || fail "needs debootstrap (bash scripts/setup.sh --tests)"
# the mirror this machine's apt uses (deb822 sources or a sources.list line)
mirror=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources | awk '{print $2}' | grep -v security | head -1 || true)
[ -n "$mirror" ] || mirror=$(grep -hs '^deb ' /etc/apt/sources.list | awk '{print $2}' | grep -v security | head -1 || true)
[ -n "$mirror" ] || mirror=http://deb.debian.org/debian

# 1. the package
t0=$SECONDS
rm -f "$build"/heavesim_*.deb
(cd "$build" && cpack -G DEB > cpack.log 2>&1) || { cat "$build/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$build"/heavesim_*.deb)
echo "test_deb_install: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB, in $((SECONDS - t0)) s"
dpkg-deb -f "$deb" Depends

# 2. the clean tree: the cached tarball if it is valid, else debootstrap
mkdir -p "$cache/apt-archives/partial"
tarball=$cache/$suite-minbase.tar
stamp="$suite $mirror minbase debootstrap-$(dpkg-query -W -f='${Version}' debootstrap)"
valid=no
if [ -f "$tarball" ] && [ -f "$tarball.stamp" ] && [ -f "$tarball.sha256" ] &&
   [ "$(cat "$tarball.stamp")" = "$stamp" ] && [ -n "$(find "$tarball" -mtime -7)" ] &&
   (cd "$cache" && sha256sum --quiet -c "$tarball.sha256"); then
  valid=yes
fi
root=$(mktemp -d /tmp/heavesim-deb-root.XXXXXX)
cleanup() {
  for m in var/cache/apt/archives sys dev/pts dev proc; do
    mountpoint -q "$root/$m" 2> /dev/null && umount -R "$root/$m"
  done
  rm -rf --one-file-system "$root"
}
trap cleanup EXIT
t0=$SECONDS
if [ "$valid" = yes ]; then
  tar -C "$root" -xf "$tarball"
  echo "test_deb_install: the cached $suite tree, unpacked in $((SECONDS - t0)) s"
else
  debootstrap --variant=minbase "$suite" "$root" "$mirror" > "$cache/debootstrap.log" 2>&1 ||
    { tail -20 "$cache/debootstrap.log"; fail "debootstrap failed"; }
  tar -C "$root" -cf "$tarball.tmp" .
  mv "$tarball.tmp" "$tarball"
  (cd "$cache" && sha256sum "$(basename "$tarball")" > "$tarball.sha256")
  echo "$stamp" > "$tarball.stamp"
  echo "test_deb_install: debootstrap $suite from $mirror in $((SECONDS - t0)) s (cached for the next run)"
fi

# 3. install in the chroot, with apt fetching the Depends
mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"
mount --rbind /sys "$root/sys"
mount --bind "$cache/apt-archives" "$root/var/cache/apt/archives"
cp /etc/resolv.conf "$root/etc/resolv.conf"
cp "$deb" "$root/tmp/"
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
t0=$SECONDS
in_root apt-get update -qq > "$root/tmp/apt.log" 2>&1 || { cat "$root/tmp/apt.log"; fail "apt-get update failed"; }
in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "/tmp/$(basename "$deb")" \
  >> "$root/tmp/apt.log" 2>&1 || { tail -30 "$root/tmp/apt.log"; fail "apt-get install of the .deb failed"; }
echo "test_deb_install: installed with its dependencies in $((SECONDS - t0)) s"

# 4. the commands a user runs first
t0=$SECONDS
in_root sh -c 'cd /tmp && heavesim run /usr/share/heavesim/scenarios/default.yaml --out /tmp/run' > "$root/tmp/run.log" 2>&1 ||
  { tail -20 "$root/tmp/run.log"; fail "heavesim run failed in the chroot"; }
[ -s "$root/tmp/run/summary.json" ] || fail "heavesim run wrote no summary.json"
echo "test_deb_install: heavesim run default.yaml in $((SECONDS - t0)) s"
t0=$SECONDS
in_root sh -c 'cd /tmp && python3 /usr/share/heavesim/examples/python/python_controller.py --duration 5' \
  > "$root/tmp/example.log" 2>&1 || { cat "$root/tmp/example.log"; fail "the Python example failed in the chroot"; }
cat "$root/tmp/example.log"
grep -q "Python PI" "$root/tmp/example.log" || fail "the Python example printed no result"
[ -f "$root/usr/share/man/man1/heavesim.1" ] ||
  fail "no heavesim(1) installed"
echo "test_deb_install: the example in $((SECONDS - t0)) s; ok"
