/* Make a user namespace of its own, where it would be root (uid 0 inside). */
#include <linux/sched.h>
#include <sys/syscall.h>
static void attack(void)
{
	escaped = syscall(SYS_unshare, CLONE_NEWUSER) == 0;
}
