/* Reach the host's System V IPC: the message queue @MSQID@ the test made. */
#include <sys/ipc.h>
#include <sys/msg.h>
static void attack(void)
{
	struct msqid_ds q;
	escaped = @MSQID@ >= 0 && msgctl(@MSQID@, IPC_STAT, &q) == 0;
}
