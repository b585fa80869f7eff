#!/bin/sh
# The AppStream metadata: valid for appstreamcli (offline), its releases the
# versions NEWS lists (the newest being this version), and its screenshots
# pictures that doc/screenshots holds.  Skips (77) without appstreamcli.
# Prints "N passed, N failed".
set -u
srcdir=${top_srcdir:-.}
CGLAB=${CGLAB:-./cglab}
xml=$srcdir/data/io.github.cglab.cglab.metainfo.xml
if ! command -v appstreamcli >/dev/null 2>&1; then
	echo "SKIP: appstreamcli is not installed"
	exit 77
fi
. "$(dirname "$0")/harness.sh"

if out=$(appstreamcli validate --no-net --pedantic "$xml" 2>&1); then
	ok "appstreamcli validates the metadata"
else
	bad "appstreamcli: $out"
fi
releases=$(sed -n 's/.*<release version="\([^"]*\)".*/\1/p' "$xml" | tr '\n' ' ')
news=$(sed -n 's/^cglab \([0-9][0-9.]*\) .*/\1/p' "$srcdir/NEWS" | tr '\n' ' ')
[ -n "$news" ] && [ "$releases" = "$news" ] && ok "the releases are NEWS's: $news" \
	|| bad "releases '$releases', NEWS '$news'"
version=$("$CGLAB" --version | sed 's/^cglab //')
[ "${releases%% *}" = "$version" ] && ok "the newest release is cglab $version" \
	|| bad "the newest release is '${releases%% *}', cglab is $version"
for url in $(sed -n 's/.*<image>\(.*\)<\/image>.*/\1/p' "$xml"); do
	[ -f "$srcdir/doc/screenshots/${url##*/}" ] && ok "screenshot ${url##*/} exists" \
		|| bad "no doc/screenshots/${url##*/}"
done
summary
