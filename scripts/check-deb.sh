#!/bin/sh
# Builds the Debian package with CPack, installs it with dpkg, checks that the binary (and the
# OpenCV module it loads for the YOLO detector), unit, configuration and LCM types jar land in
# their FHS places, that the service user exists and the service is left disabled, rates the
# installed unit with systemd-analyze, then purges the package (and the service user, when it did
# not exist before) so that the machine is left as it was.
# Idempotent. As root: scripts/check-deb.sh [BUILD_DIR]   (default build/deb)
set -eu

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-"$ROOT/build/deb"}
UNIT=/usr/lib/systemd/system/uavtrack.service

if [ "$(id -u)" != 0 ]; then
  echo "check-deb: run as root (dpkg -i, the service user)" >&2
  exit 2
fi
if dpkg-query -W -f='${Status}' uavtrack 2>/dev/null | grep -q "ok installed"; then
  echo "check-deb: uavtrack is already installed here; not touching it" >&2
  exit 2
fi
user_existed=no
getent passwd uavtrack >/dev/null && user_existed=yes
group_existed=no
getent group uavtrack >/dev/null && group_existed=yes

restore() {
  dpkg --purge uavtrack >/dev/null 2>&1 || true
  if [ "$user_existed" = no ] && getent passwd uavtrack >/dev/null; then userdel uavtrack; fi
  if [ "$group_existed" = no ] && getent group uavtrack >/dev/null; then groupdel uavtrack; fi
}
trap restore EXIT

launcher=""
command -v ccache >/dev/null && launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
echo "== building the package in $BUILD"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_INSTALL_PREFIX=/usr -DUAVTRACK_BUILD_TESTS=OFF $launcher >/dev/null
cmake --build "$BUILD" -j2 >/dev/null
rm -f "$BUILD"/uavtrack_*.deb
(cd "$BUILD" && cpack -G DEB >/dev/null)
DEB=$(ls "$BUILD"/uavtrack_*.deb)
echo "package: $(basename "$DEB")"
dpkg-deb --field "$DEB" Package Version Depends
echo "== installing"
dpkg -i "$DEB" >/dev/null

failures=0
check() {
  if sh -c "$2" >/dev/null 2>&1; then
    echo "ok    $1"
  else
    echo "FAIL  $1"
    failures=$((failures + 1))
  fi
}
jar=$(dpkg -L uavtrack | grep '^/usr/share/java/.*\.jar$' || true)
check "binary /usr/bin/uavtrack runs" "/usr/bin/uavtrack --help"
module=$(dpkg -L uavtrack | grep '/uavtrack/libuavtrack_opencv\.so$' || true)
check "OpenCV module ${module:-missing}, and the binary itself starts without OpenCV" \
  "test -n '$module' && ! ldd /usr/bin/uavtrack | grep -q libopencv"
# A file that is no ONNX model: the module loads and OpenCV's importer names what is wrong.
check "the installed binary loads its module for the YOLO detector" \
  "/usr/bin/uavtrack replay /etc/uavtrack/uavtrack.yaml --config /etc/uavtrack/uavtrack.yaml \
     --set detect.detector=yolo --set detect.yolo.model_path=/etc/uavtrack/uavtrack.yaml 2>&1 |
   grep -q 'not an ONNX model'"
check "Depends names libpcap0.8 and libsystemd0, which the binary opens on demand" \
  "dpkg-deb --field '$DEB' Depends | grep -q 'libpcap0.8' &&
   dpkg-deb --field '$DEB' Depends | grep -q 'libsystemd0'"
# A pcap file header and no record: read through libpcap, which the binary opens on demand.
capture=$(mktemp --suffix=.pcap)
printf '\324\303\262\241\002\000\004\000\000\000\000\000\000\000\000\000\377\377\000\000\001\000\000\000' >"$capture"
check "the installed binary reads a capture through libpcap" \
  "/usr/bin/uavtrack replay '$capture' 2>&1 | grep -q '^records   0 read'"
rm -f "$capture"
check "unit $UNIT" "test -f $UNIT"
check "configuration /etc/uavtrack/uavtrack.yaml, a conffile" \
  "dpkg-query -W -f='\${Conffiles}' uavtrack | grep -q /etc/uavtrack/uavtrack.yaml"
check "the installed configuration passes --check-config" \
  "/usr/bin/uavtrack run --check-config --config /etc/uavtrack/uavtrack.yaml"
check "LCM types jar ${jar:-missing} (javac classes of the messages)" \
  "test -n '$jar' && { unzip -l '$jar' 2>/dev/null || jar tf '$jar'; } | grep -q 'uavtrack/track_state_t.class'"
check "sysusers and tmpfiles snippets" \
  "test -f /usr/lib/sysusers.d/uavtrack.conf && test -f /usr/lib/tmpfiles.d/uavtrack.conf"
check "service user uavtrack exists (system account, no login)" \
  "getent passwd uavtrack | grep -q ':/usr/sbin/nologin\$\|:/sbin/nologin\$\|:/bin/false\$'"
check "the unit runs as that user" "grep -q '^User=uavtrack' $UNIT"
check "the service is not enabled" \
  "! systemctl --root=/ is-enabled --quiet uavtrack.service && ! ls /etc/systemd/system/*.wants/uavtrack.service"
echo "== systemd-analyze security --offline=true $UNIT"
systemd-analyze security --offline=true "$UNIT" 2>&1 | tail -1
exposure=$(systemd-analyze security --offline=true "$UNIT" 2>&1 | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
check "exposure ${exposure:-unknown} <= 2.0" "test -n '$exposure' && awk 'BEGIN { exit !($exposure <= 2.0) }'"

echo "== purging"
trap - EXIT
restore
check "package gone" "! dpkg-query -W -f='\${Status}' uavtrack | grep -q 'ok installed'"
check "files gone" "test ! -e /usr/bin/uavtrack && test ! -e $UNIT && test ! -e /etc/uavtrack"
check "service user as before ($user_existed)" \
  "test \"\$(getent passwd uavtrack >/dev/null && echo yes || echo no)\" = $user_existed"
check "/var/lib/uavtrack gone" "test ! -e /var/lib/uavtrack"
if [ "$failures" -ne 0 ]; then
  echo "check-deb: $failures check(s) failed"
  exit 1
fi
echo "check-deb: all checks passed"
