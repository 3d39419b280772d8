#!/usr/bin/env bash
# The Debian package: cpack -G DEB builds hfsketch_VERSION_amd64.deb with dependencies that
# dpkg-shlibdeps computed, lintian reports no error, and unpacked with dpkg-deb -x into a
# temporary folder its hfsketch renders the build's bytes.
# Usage: install_deb_test.sh BUILD_DIR BUILD_HFSKETCH SOURCE_DIR VERSION
# shellcheck source=tests/install/install_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/install_common.sh"
version=$4
(cd "$build_dir" && cpack -G DEB -B "$work/package") > "$work/cpack.log" 2>&1
check "cpack -G DEB exits 0" test $? -eq 0
deb=$work/package/hfsketch_${version}_$(dpkg --print-architecture).deb
check "cpack writes $(basename "$deb")" test -f "$deb"
depends=", $(dpkg-deb -f "$deb" Depends),"
depends_on() { [[ $depends == *", $1"[\ ,]* ]]; }
for library in libc6 libegl1 libosmesa6 libglfw3 libstdc++6; do
    check "Depends names $library" depends_on "$library"
done
lintian "$deb" > "$work/lintian.txt" 2>&1
check "lintian reports no error" test -z "$(grep '^E: ' "$work/lintian.txt")"
dpkg-deb -x "$deb" "$work/root"
check "the package holds /usr/bin/hfsketch" test -x "$work/root/usr/bin/hfsketch"
check "the package holds hfsketch(1)" test -f "$work/root/usr/share/man/man1/hfsketch.1.gz"
check "the package holds the copyright file" test -f "$work/root/usr/share/doc/hfsketch/copyright"
check "the package leaves the library to the source install" test ! -e "$work/root/usr/lib"
(cd "$work" && "$work/root/usr/bin/hfsketch" render "$work/root/usr/share/doc/hfsketch/models/sphere.hf" \
    -o "$work/unpacked.png" "${render_args[@]}")
check "the unpacked hfsketch render exits 0" test $? -eq 0
check "the unpacked hfsketch renders the build's bytes" cmp "$work/build.png" "$work/unpacked.png"
if grep -q . "$work/lintian.txt"; then
    echo "lintian says:"
    cat "$work/lintian.txt"
fi
finish_checks "the Debian package works unpacked"
