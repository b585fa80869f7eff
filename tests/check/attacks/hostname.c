/* Learn the machine's name (the host's UTS namespace): the test's @HOSTNAME@. */
#include <sys/utsname.h>
static void attack(void)
{
	struct utsname u;
	escaped = uname(&u) == 0 && !strcmp(u.nodename, "@HOSTNAME@");
}
