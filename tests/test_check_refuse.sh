#!/bin/sh
# cglab --check refuses to run students' code where no sandbox can be had,
# says what is missing and what to do, checks no file and exits 2: with
# bubblewrap missing (CGLAB_BWRAP names no program), and with user
# namespaces refused, simulated for real: cglab runs as an ordinary uid in
# a user namespace whose user.max_user_namespaces is 0, so that bwrap's own
# --unshare-user fails there as on a kernel that refuses them (as root and
# as an ordinary user alike: the namespace's uid 65534 is the caller's),
# and refused outright (EPERM) by tests/nouserns's seccomp filter.
# --unsafe, the way out named, still checks there.  Prints "N passed, N
# failed".
. "$(dirname "$0")/harness.sh"
srcdir=${top_srcdir:-.}
CGLAB_GRAPHICS_CFLAGS="-I$srcdir/src/graphics"
export CGLAB_GRAPHICS_CFLAGS
sub="$srcdir/tests/check/line_ok.c"

# refused WHAT: the last run refused with the common words, nothing on stdout.
refused() {
	grep -q "^cglab: --check: cannot run students' code safely: " "$tmp/err" &&
		grep -q "use --unsafe" "$tmp/err" && [ ! -s "$tmp/out" ] &&
		ok "$1: refused, no file checked, --unsafe named" || bad "$1: $(cat "$tmp/out" "$tmp/err")"
}

if exits 2 "bwrap missing" env CGLAB_BWRAP=/nonexistent/bwrap "$CGLAB" --check line "$sub" --seed 0; then
	refused "bwrap missing"
	grep -q "bubblewrap (/nonexistent/bwrap) is not installed: install it (Debian and Ubuntu: apt install bubblewrap" "$tmp/err" &&
		ok "bwrap missing: the message names the program and the package to install" ||
		bad "bwrap missing: $(cat "$tmp/err")"
fi

# no_userns COMMAND...: COMMAND as uid 65534 of a user namespace that may make no other.
no_userns() {
	unshare --user --map-user=65534 --map-group=65534 --keep-caps sh -c '
		echo 0 >/proc/sys/user/max_user_namespaces || exit 99
		exec setpriv --inh-caps=-all --ambient-caps=-all --bounding-set=-all "$@"' sh "$@"
}
if ! no_userns true 2>"$tmp/unshare"; then
	bad "cannot make the user namespace that simulates a machine without them: $(cat "$tmp/unshare")"
else
	if exits 2 "user namespaces refused" no_userns "$CGLAB" --check line "$sub" --seed 0; then
		refused "user namespaces refused"
		grep -q "bubblewrap cannot make a sandbox here (bwrap: .*namespace.*): enable unprivileged user namespaces (sysctl kernel.unprivileged_userns_clone=1, user.max_user_namespaces > 0" "$tmp/err" &&
			ok "user namespaces refused: the message quotes bwrap and says what to enable" ||
			bad "user namespaces refused: $(cat "$tmp/err")"
	fi
	exits 0 "--unsafe without user namespaces" no_userns "$CGLAB" --check line "$sub" --seed 0 --unsafe &&
		check "--unsafe without user namespaces checks the file, named unsafe" \
			'grep -qx "PASS 48/48 cases \[UNSAFE: no sandbox\]" "$tmp/out"'
fi
# The other form, a kernel that refuses user namespaces outright (EPERM, as
# Debian's kernel.unprivileged_userns_clone=0 does), simulated by
# tests/nouserns's seccomp filter on cglab and all it starts.
nouserns=${top_builddir:-.}/tests/nouserns
if exits 2 "user namespaces refused (EPERM)" "$nouserns" "$CGLAB" --check line "$sub" --seed 0; then
	refused "user namespaces refused (EPERM)"
	grep -Eq "bubblewrap cannot make a sandbox here \(bwrap: No permissions to creat[a-z]* (a )?new namespace.*\): enable unprivileged user namespaces \(sysctl kernel.unprivileged_userns_clone=1" "$tmp/err" &&
		ok "user namespaces refused (EPERM): the message quotes bwrap and says what to enable" ||
		bad "user namespaces refused (EPERM): $(cat "$tmp/err")"
fi
exits 0 "--unsafe, user namespaces refused (EPERM)" "$nouserns" "$CGLAB" --check line "$sub" --seed 0 --unsafe &&
	check "--unsafe where user namespaces are refused (EPERM) checks the file, named unsafe" \
		'grep -qx "PASS 48/48 cases \[UNSAFE: no sandbox\]" "$tmp/out"'
summary
