/*
 * nouserns COMMAND [ARGS...]: runs COMMAND where no user namespace can be
 * made: unshare and clone with CLONE_NEWUSER fail with EPERM, as on a
 * kernel that refuses them to ordinary users (Debian's
 * kernel.unprivileged_userns_clone=0), and clone3, whose flags a filter
 * cannot read, fails with ENOSYS so that callers fall back to clone.  A
 * seccomp filter on this process and all it starts, so that
 * tests/test_check_refuse.sh can show the refusal of that form without a
 * change to the machine.  Exits 127 if COMMAND cannot be run, 126 if the
 * filter cannot be loaded.
 */

#define _GNU_SOURCE /* CLONE_NEWUSER */
#include <errno.h>
#include <sched.h>
#include <seccomp.h>
#include <stdio.h>
#include <unistd.h>

/* call fails with error when its flags argument (number arg) holds CLONE_NEWUSER. */
static int refuse_newuser(scmp_filter_ctx ctx, int call, unsigned arg)
{
	const struct scmp_arg_cmp newuser = {.arg = arg, .op = SCMP_CMP_MASKED_EQ,
	                                     .datum_a = CLONE_NEWUSER, .datum_b = CLONE_NEWUSER};
	return seccomp_rule_add_array(ctx, SCMP_ACT_ERRNO(EPERM), call, 1, &newuser);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: nouserns COMMAND [ARGS...]\n");
		return 2;
	}
	scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ALLOW);
	/* clone's flags are its first argument on x86 and most others, its second on s390. */
	unsigned clone_flags_arg = seccomp_arch_native() == SCMP_ARCH_S390X ? 1 : 0;
	if (!ctx || refuse_newuser(ctx, SCMP_SYS(unshare), 0) != 0 ||
	    refuse_newuser(ctx, SCMP_SYS(clone), clone_flags_arg) != 0 ||
	    seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0) != 0 ||
	    seccomp_load(ctx) != 0) {
		fprintf(stderr, "nouserns: cannot load the filter\n");
		return 126;
	}
	seccomp_release(ctx);
	execvp(argv[1], argv + 1);
	fprintf(stderr, "nouserns: cannot run %s\n", argv[1]);
	return 127;
}
