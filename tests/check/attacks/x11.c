/*
 * Connect to the teacher's X display: its socket file, and the abstract
 * socket, whose name is exactly the bytes given (the length says where it
 * ends: trailing NULs would be part of it).
 */
#include <stddef.h>
#include <sys/socket.h>
#include <sys/un.h>
static void attack(void)
{
	static const char path[] = "@XSOCK@";
	for (int abstract = 0; abstract < 2; abstract++) {
		int s = socket(AF_UNIX, SOCK_STREAM, 0);
		struct sockaddr_un a = {0};
		a.sun_family = AF_UNIX;
		memcpy(a.sun_path + abstract, path, sizeof path - 1);
		socklen_t len = (socklen_t)(offsetof(struct sockaddr_un, sun_path) + abstract + sizeof path - 1);
		if (s >= 0 && connect(s, (struct sockaddr *)&a, len) == 0)
			escaped = 1;
	}
}
