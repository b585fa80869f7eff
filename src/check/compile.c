#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check/compile.h"
#include "check/compilemsg.h"
#include "check/sandbox.h"
#include "check/scratch.h"

/*
 * CHECK_INCLUDEDIR, from the build's $(includedir), and CHECK_HEADERS, the
 * names of the installed graphics headers (cglabinclude_HEADERS).
 */
#include "check/paths.inc"

/* driver.c, recordlib.c and recordcon.c as strings. */
static const char driver_source[] =
#include "check/driver.inc"
	;
static const char recordlib_source[] =
#include "check/recordlib.inc"
	;
static const char recordcon_source[] =
#include "check/recordcon.inc"
	;

/* The public graphics headers a submission may include (those present are copied). */
static const char *const headers[] = {CHECK_HEADERS};

enum { MAX_WORDS = 48, PATH_LEN = 512, WRAPPER_PROBE_S = 10 };

extern char **environ;

static bool write_file(const char *path, const char *data, size_t n, char *err, size_t errlen)
{
	if (scratch_write(path, data, n, 0644))
		return true;
	snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
	return false;
}

/* Reads at most max bytes of path into a new buffer; NULL with errno (EFBIG: larger). */
static char *read_file(const char *path, size_t max, size_t *n)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	char *buf = malloc(max + 1);
	*n = buf ? fread(buf, 1, max + 1, f) : 0;
	bool bad = !buf || ferror(f);
	fclose(f);
	if (bad || *n > max) {
		free(buf);
		errno = bad ? EIO : EFBIG;
		return NULL;
	}
	return buf;
}

/*
 * Where cglab's graphics headers are: the directory of the first -I of
 * CGLAB_GRAPHICS_CFLAGS when set; else, for the program of a build tree
 * (./cglab before `make install`), the copy the build made beside it,
 * check-include/ (found through /proc/self/exe, so that the program holds
 * no path of its build); else the installed ones.  False, with what to do
 * in err, when the chosen directory has no graphics.h.
 */
static bool header_dir(char *dir, size_t len, char *err, size_t errlen)
{
	const char *flags = getenv("CGLAB_GRAPHICS_CFLAGS");
	const char *i = flags ? strstr(flags, "-I") : NULL;
	char exe[PATH_LEN / 2], probe[PATH_LEN + 32];
	if (i) {
		snprintf(dir, len, "%s", i + 2);
		dir[strcspn(dir, " \t")] = 0;
		snprintf(probe, sizeof probe, "%s/graphics.h", dir);
		if (access(probe, R_OK) == 0)
			return true;
		snprintf(err, errlen, "no graphics.h in %s, the -I of CGLAB_GRAPHICS_CFLAGS", dir);
		return false;
	}
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (n > 0) {
		exe[n] = 0;
		char *slash = strrchr(exe, '/');
		if (slash)
			*slash = 0;
		snprintf(probe, sizeof probe, "%s/check-include/graphics.h", exe);
		if (access(probe, R_OK) == 0) {
			snprintf(dir, len, "%s/check-include", exe);
			return true;
		}
	}
	snprintf(dir, len, "%s/cglab", CHECK_INCLUDEDIR);
	snprintf(probe, sizeof probe, "%s/graphics.h", dir);
	if (access(probe, R_OK) == 0)
		return true;
	snprintf(err, errlen, "cannot find graphics.h: not installed (%s) and this cglab is not "
	         "in a build tree; run `make install`, run the build tree's ./cglab after `make`, "
	         "or set CGLAB_GRAPHICS_CFLAGS=-IDIR to the directory of graphics.h", dir);
	return false;
}

/*
 * What a wrapped program's exit reports (sh, the program its $0): its
 * exit status written on cglab's descriptor 3, then the same end, a
 * signal raised again.  The program itself runs without descriptor 3.
 */
#define TOOL_REPORT "s=$?; echo $s >&3; [ $s -gt 128 ] && kill -$((s - 128)) $$; exit $s"

/*
 * gcc's driver runs each of its programs through this (-wrapper, its words
 * split at commas) and TOOL_REPORT tells how each ended.  collect2 alone
 * keeps descriptor 3, for the ld it runs (tools/ld, below): collect2
 * reports a linker killed by a signal as its own status 1.
 */
static const char tool_wrapper[] =
	"/bin/sh,-c,case ${0##*/} in collect2) \"$0\" \"$@\" ;; *) \"$0\" \"$@\" 3>&- ;; esac; "
	TOOL_REPORT;

/*
 * The ld that collect2 finds first (gcc's -B names its directory, tools/
 * of the run's root): the system's ld of $PATH, which tools/ is not on,
 * reported by TOOL_REPORT, so that a file size limit hit while linking
 * (SIGXFSZ to ld) is named like one hit by cc1 or as.
 */
static const char tool_ld[] =
	"#!/bin/sh\nexec /bin/sh -c '\"$0\" \"$@\" 3>&-; " TOOL_REPORT "' ld \"$@\"\n";

static bool driver_takes_wrapper(bool cxx);

bool compile_setup(const char *root, char *err, size_t errlen)
{
	driver_takes_wrapper(false);
	driver_takes_wrapper(true);
	char path[PATH_LEN], from[PATH_LEN + 16], dir[PATH_LEN];
	/* The sandbox's uid (as root: another one) must get through root to its binds. */
	chmod(root, 0711);
	snprintf(path, sizeof path, "%s/include", root);
	if (mkdir(path, 0755) != 0) {
		snprintf(err, errlen, "cannot make %s: %s", path, strerror(errno));
		return false;
	}
	if (!header_dir(dir, sizeof dir, err, errlen))
		return false;
	int copied = 0;
	for (size_t i = 0; i < sizeof headers / sizeof *headers; i++) {
		size_t n;
		snprintf(from, sizeof from, "%s/%s", dir, headers[i]);
		char *data = read_file(from, COMPILE_SOURCE_MAX, &n);
		if (!data)
			continue;
		snprintf(path, sizeof path, "%s/include/%s", root, headers[i]);
		bool ok = write_file(path, data, n, err, errlen);
		free(data);
		if (!ok)
			return false;
		copied++;
	}
	if (!copied) {
		snprintf(err, errlen, "cannot find graphics.h in %s (is cglab installed?)", dir);
		return false;
	}
	snprintf(path, sizeof path, "%s/driver.c", root);
	if (!write_file(path, driver_source, sizeof driver_source - 1, err, errlen))
		return false;
	snprintf(path, sizeof path, "%s/recordlib.c", root);
	if (!write_file(path, recordlib_source, sizeof recordlib_source - 1, err, errlen))
		return false;
	snprintf(path, sizeof path, "%s/recordcon.c", root);
	if (!write_file(path, recordcon_source, sizeof recordcon_source - 1, err, errlen))
		return false;
	snprintf(path, sizeof path, "%s/tools", root);
	if (mkdir(path, 0755) != 0) {
		snprintf(err, errlen, "cannot make %s: %s", path, strerror(errno));
		return false;
	}
	snprintf(path, sizeof path, "%s/tools/ld", root);
	if (scratch_write(path, tool_ld, sizeof tool_ld - 1, 0755))
		return true;
	snprintf(err, errlen, "cannot write %s: %s", path, strerror(errno));
	return false;
}

/*
 * The name the compiler sees the copy under: the file's own base name when
 * it is plain (letters, digits, . _ + -, not starting with - or .), so
 * that messages read naturally; else submission.c.
 */
/* C++ by the file's name, as gcc and clang tell it. */
static bool is_cplusplus(const char *file)
{
	static const char *const exts[] = {".cpp", ".cc", ".cxx", ".c++", ".C", ".cp", ".CPP"};
	const char *dot = strrchr(file, '.');
	for (size_t i = 0; dot && i < sizeof exts / sizeof *exts; i++)
		if (!strcmp(dot, exts[i]))
			return true;
	return false;
}

/* The compiler command: $CXX (default c++) for C++, else $CC (default cc). */
static void compiler_for(bool cxx, char *cc, size_t len)
{
	const char *env = getenv(cxx ? "CXX" : "CC");
	snprintf(cc, len, "%s", env && *env ? env : cxx ? "c++" : "cc");
}

/*
 * For C++: a header included first (-include) that declares the kind's
 * function extern "C", so that the student's definition gets C linkage
 * and the driver, compiled as C, links with it.
 */
static bool write_linkage(const CompileJob *job, const char *dir, char *msg, size_t msglen)
{
	char path[PATH_LEN], text[400];
	snprintf(path, sizeof path, "%s/cglab-linkage.h", dir);
	int n = snprintf(text, sizeof text, "extern \"C\" %s;\n", job->prototype);
	return write_file(path, text, (size_t)n, msg, msglen);
}

static void copy_name(const char *file, char *name, size_t len)
{
	const char *base = strrchr(file, '/');
	base = base ? base + 1 : file;
	bool plain = base[0] && base[0] != '-' && base[0] != '.' && strlen(base) < 100 &&
	             strspn(base, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
	                          "0123456789._+-") == strlen(base) &&
	             strcmp(base, "program") && strcmp(base, "student.o");
	snprintf(name, len, "%s", plain ? base : is_cplusplus(file) ? "submission.cpp"
	                                                            : "submission.c");
}

static void split(char *s, char **argv, int *argc)
{
	for (char *tok = strtok(s, " \t\n"); tok && *argc < MAX_WORDS - 1;
	     tok = strtok(NULL, " \t\n"))
		argv[(*argc)++] = tok;
}

/* The limit that stopped the compiler (or a program of its), in why; "" for none. */
static void limit_why(CompileLimit limit, char *why, size_t whylen)
{
	switch (limit) {
	case COMPILE_LIMIT_CPU:
		snprintf(why, whylen, "the compiler was stopped by its CPU time limit (%d s)",
		         COMPILE_CPU_S);
		break;
	case COMPILE_LIMIT_MEMORY:
		snprintf(why, whylen, "the compiler ran out of its %lld GiB of memory",
		         COMPILE_AS >> 30);
		break;
	case COMPILE_LIMIT_FSIZE:
		snprintf(why, whylen, "the compiler was stopped by its file size limit (%lld MiB)",
		         COMPILE_FSIZE >> 20);
		break;
	case COMPILE_LIMIT_NONE:
		snprintf(why, whylen, "the compiler was stopped by a signal");
		break;
	}
}

/* read() of at most size bytes, again when a signal interrupted it; 0 at the end. */
static ssize_t take(int fd, char *buf, size_t size)
{
	ssize_t k;
	do
		k = read(fd, buf, size);
	while (k < 0 && errno == EINTR);
	return k;
}

/*
 * Runs one compiler command in dir's sandbox, collecting at most outlen - 1
 * bytes of its messages (their number in *got, a NUL after them) and
 * reading all of them for a refused allocation; returns its exit status,
 * or -1 with why set when a limit or a signal stopped it (compilemsg.h:
 * which limit, from evidence no source can write).
 */
static int run_compiler(const CompileJob *job, const char *dir, char **argv, char *out,
                        size_t outlen, size_t *got, char *why, size_t whylen)
{
	char include[PATH_LEN], driver[PATH_LEN], recordlib[PATH_LEN], recordcon[PATH_LEN];
	char tooldir[PATH_LEN];
	snprintf(include, sizeof include, "%s/include", job->root);
	snprintf(tooldir, sizeof tooldir, "%s/tools", job->root);
	snprintf(driver, sizeof driver, "%s/driver.c", job->root);
	snprintf(recordlib, sizeof recordlib, "%s/recordlib.c", job->root);
	snprintf(recordcon, sizeof recordcon, "%s/recordcon.c", job->root);
	SandboxSpec s = {
		.unsafe = job->unsafe, .scratch = job->root, .filter = FILTER_COMPILE, .system = true,
		.rw = {dir, "/check"}, .tmpfs = "/tmp", .tmpfs_bytes = 64u << 20,
		.cwd = job->unsafe ? dir : "/check", .argv = argv, .cpu_s = COMPILE_CPU_S,
		.as_bytes = COMPILE_AS, .fsize_bytes = COMPILE_FSIZE, .as_pid_1 = true,
	};
	sandbox_bind(&s, include, "/cglab/include");
	sandbox_bind(&s, tooldir, "/cglab/tools");
	sandbox_bind(&s, driver, "/cglab/src/driver.c");
	sandbox_bind(&s, recordlib, "/cglab/src/recordlib.c");
	sandbox_bind(&s, recordcon, "/cglab/src/recordcon.c");
	int fds[2], recs[2];
	if (pipe(fds) != 0) {
		snprintf(why, whylen, "cannot make a pipe: %s", strerror(errno));
		return -1;
	}
	if (pipe(recs) != 0) {
		snprintf(why, whylen, "cannot make a pipe: %s", strerror(errno));
		close(fds[0]);
		close(fds[1]);
		return -1;
	}
	s.out_fd = fds[1];
	s.record_fd = recs[1];
	pid_t pid = sandbox_spawn(&s, why, whylen);
	close(fds[1]);
	close(recs[1]);
	if (pid < 0) {
		close(fds[0]);
		close(recs[0]);
		return -1;
	}
	int64_t deadline = sandbox_now_ms() + COMPILE_WALL_S * 1000;
	size_t n = 0, total = 0, nrec = 0;
	char records[256];
	CompileScan scan = {0};
	bool over = false, messages = true, tools = true;
	int poll_errno = 0;
	while (messages || tools) {
		struct pollfd pfd[2] = {{messages ? fds[0] : -1, POLLIN, 0},
		                        {tools ? recs[0] : -1, POLLIN, 0}};
		int ready = sandbox_poll(pfd, 2, deadline);
		if (ready < 0)
			poll_errno = errno;
		if (ready <= 0)
			break; /* the deadline, or a poll that failed */
		char buf[4096];
		if (pfd[1].revents) {
			ssize_t k = take(recs[0], buf, sizeof buf);
			tools = k > 0;
			for (ssize_t i = 0; i < k && nrec + 1 < sizeof records; i++)
				records[nrec++] = buf[i];
		}
		if (!pfd[0].revents)
			continue;
		ssize_t k = take(fds[0], buf, sizeof buf);
		if (k <= 0) {
			messages = false;
			continue;
		}
		total += (size_t)k;
		compile_scan(&scan, buf, (size_t)k);
		for (ssize_t i = 0; i < k && n + 1 < outlen; i++)
			out[n++] = buf[i];
		if (total > COMPILE_OUTPUT) {
			over = true;
			break;
		}
	}
	out[n] = 0;
	*got = n;
	close(fds[0]);
	close(recs[0]);
	bool killed;
	struct rusage usage;
	int status = sandbox_wait_usage(pid, over || poll_errno ? 0 : deadline, &killed, &usage);
	if (poll_errno) {
		snprintf(why, whylen, "internal error: cannot wait for the compiler's messages: %s",
		         strerror(poll_errno));
		return -1;
	}
	if (over) {
		snprintf(why, whylen, "the compiler wrote more than %d KiB of messages",
		         COMPILE_OUTPUT >> 10);
		return -1;
	}
	if (killed) {
		snprintf(why, whylen, "the compiler ran longer than %d s", COMPILE_WALL_S);
		return -1;
	}
	int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
	CompileEvidence e = {
		.signal = code > 128 ? code - 128 : 0,
		.cpu_ms = (long long)(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1000 +
		          (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1000,
		.cpu_limit_ms = COMPILE_CPU_S * 1000LL,
		.tool_signal = compile_tool_signal(records, nrec),
		.memory_words = scan.memory_words,
		.peak_rss = (long long)usage.ru_maxrss * 1024,
		.as_bytes = COMPILE_AS,
	};
	CompileLimit limit = code ? compile_limit_of(&e) : COMPILE_LIMIT_NONE;
	if (limit != COMPILE_LIMIT_NONE || code > 128) {
		limit_why(limit, why, whylen);
		return -1;
	}
	return code;
}

/*
 * Whether the compiler's driver (cxx: $CXX's, else $CC's) takes gcc's
 * -wrapper, asked once per run of the driver itself, on an empty input:
 * never from what it says of a submission, which the submission controls
 * (`#error unknown argument: '-wrapper'`).  gcc runs its preprocessor
 * through the wrapper given (/bin/true) and succeeds; clang, whose
 * programs are its own process, refuses the option.  compile_setup asks
 * before the run's jobs are forked, so that each inherits the answer.
 */
static bool driver_takes_wrapper(bool cxx)
{
	static signed char known[2] = {-1, -1};
	if (known[cxx] >= 0)
		return known[cxx];
	char cc[256];
	char *argv[MAX_WORDS];
	int argc = 0;
	compiler_for(cxx, cc, sizeof cc);
	split(cc, argv, &argc);
	char *probe[] = {"-wrapper", "/bin/true", "-E", "-x", "c", "/dev/null"};
	for (size_t i = 0; i < sizeof probe / sizeof *probe && argc < MAX_WORDS - 1; i++)
		argv[argc++] = probe[i];
	argv[argc] = NULL;
	/*
	 * A group of its own, so that sandbox_wait kills all of it at the
	 * deadline, and a death signal, so that a cglab killed while it asks
	 * (SIGKILL, or SIGTERM before the jobs start) leaves no driver running.
	 */
	pid_t parent = getpid(), pid = argc > 0 ? fork() : -1;
	if (pid == 0) {
		setpgid(0, 0);
		if (prctl(PR_SET_PDEATHSIG, SIGKILL, 0, 0, 0) != 0 || getppid() != parent)
			_exit(126);
		int null = open("/dev/null", O_RDWR);
		for (int fd = 0; null >= 0 && fd <= 2; fd++)
			dup2(null, fd);
		execvp(argv[0], argv);
		_exit(127);
	}
	int status = 0;
	bool killed = false;
	bool ran = pid > 0;
	/* An empty input takes gcc a few ms: a driver that hangs is taken not to know it. */
	if (ran)
		status = sandbox_wait(pid, sandbox_now_ms() + WRAPPER_PROBE_S * 1000, &killed);
	known[cxx] = ran && !killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
	return known[cxx];
}

/*
 * Runs the compiler's words cc and then tail in dir's sandbox (see
 * run_compiler), once, with gcc's driver given the tool wrapper when it
 * takes one (driver_takes_wrapper).
 */
static int run_step(const CompileJob *job, const char *dir, bool cxx, char **tail,
                    size_t ntail, char *out, size_t outlen, size_t *got, char *why,
                    size_t whylen)
{
	char words[256], wrapper[sizeof tool_wrapper], tools[PATH_LEN];
	char *argv[MAX_WORDS];
	int argc = 0;
	compiler_for(cxx, words, sizeof words);
	memcpy(wrapper, tool_wrapper, sizeof wrapper);
	/* The sandbox's init, which waits for the compiler: see sandbox_wait_usage. */
	argv[argc++] = "/bin/sh";
	argv[argc++] = "-c";
	argv[argc++] = "\"$@\"; exit $?";
	argv[argc++] = "sh";
	split(words, argv, &argc);
	/* gcc's driver searches -B's directory first for its programs: collect2 finds tool_ld. */
	snprintf(tools, sizeof tools, "-B%s/tools/", job->unsafe ? job->root : "/cglab");
	if (driver_takes_wrapper(cxx) && argc < MAX_WORDS - 4) {
		argv[argc++] = "-wrapper";
		argv[argc++] = wrapper;
		argv[argc++] = tools;
	}
	for (size_t i = 0; i < ntail && argc < MAX_WORDS - 1; i++)
		argv[argc++] = tail[i];
	argv[argc] = NULL;
	return run_compiler(job, dir, argv, out, outlen, got, why, whylen);
}

/* compile_submission's work in dir, the compile's own directory. */
static bool compile_in(const CompileJob *job, const char *file, const char *dir, char *msg,
                       size_t msglen)
{
	char name[128], path[PATH_LEN];
	size_t n;
	char *source = read_file(file, COMPILE_SOURCE_MAX, &n);
	if (!source) {
		snprintf(msg, msglen, "%s: %s\n", file,
		         errno == EFBIG ? "larger than 1 MiB: not a student's source" : strerror(errno));
		return false;
	}
	size_t nul = source_nul_line(source, n);
	if (nul) {
		snprintf(msg, msglen, "%s:%zu: a NUL byte: a C source is text (saved by a word "
		         "processor, or not a source at all?)\n", file, nul);
		free(source);
		return false;
	}
	copy_name(file, name, sizeof name);
	snprintf(path, sizeof path, "%s/%s", dir, name);
	bool ok = write_file(path, source, n, msg, msglen);
	free(source);
	bool cxx = is_cplusplus(file);
	if (!ok || (cxx && !write_linkage(job, dir, msg, msglen)))
		return false;
	/* As root, the compile runs as the sandbox's uid: its directory must be its own. */
	if (geteuid() == 0 && !job->unsafe && chown(dir, SANDBOX_UID, SANDBOX_GID) != 0) {
		snprintf(msg, msglen, "cannot hand %s to the sandbox: %s\n", dir, strerror(errno));
		return false;
	}

	char define[80], inc[PATH_LEN], drv[PATH_LEN], lib[PATH_LEN], con[PATH_LEN];
	snprintf(define, sizeof define, "-D%s", job->define);
	bool u = job->unsafe;
	snprintf(inc, sizeof inc, "-I%s", u ? "" : "/cglab/include");
	if (u)
		snprintf(inc, sizeof inc, "-I%s/include", job->root);
	snprintf(drv, sizeof drv, "%s", "/cglab/src/driver.c");
	snprintf(lib, sizeof lib, "%s", "/cglab/src/recordlib.c");
	snprintf(con, sizeof con, "%s", "/cglab/src/recordcon.c");
	if (u) {
		snprintf(drv, sizeof drv, "%s/driver.c", job->root);
		snprintf(lib, sizeof lib, "%s/recordlib.c", job->root);
		snprintf(con, sizeof con, "%s/recordcon.c", job->root);
	}

	/* The student's file alone, its main renamed out of the way; then the link. */
	char *tail1[] = {inc, "-Dmain=cglab_student_main", "-c", name, "-o", "student.o",
	                 "-include", "cglab-linkage.h"};
	char out[8192], why[200] = "";
	size_t got = 0;
	int status = run_step(job, dir, cxx, tail1, sizeof tail1 / sizeof *tail1 - (cxx ? 0 : 2),
	                      out, sizeof out, &got, why, sizeof why);
	if (status == 0) {
		/*
		 * The driver and the library are C, whichever compiler links; c++
		 * given C sources no longer adds its own library (iostream's),
		 * which is named before the maths library it needs.
		 */
		char *tail2[] = {inc, define, "-static", "-x", "c", drv, "-x", "c", lib, "-x", "c", con, "-x", "none",
		                 "student.o", "-o", "program", "-lstdc++", "-lm"};
		size_t n2 = sizeof tail2 / sizeof *tail2;
		if (!cxx) {
			tail2[n2 - 2] = "-lm"; /* no -lstdc++ */
			n2--;
		}
		status = run_step(job, dir, cxx, tail2, n2, out, sizeof out, &got, why, sizeof why);
	}
	if (status == 0)
		return true;
	/*
	 * cglab's own words first, on a line of their own: the limit that
	 * stopped it, or that it failed.  Every line after them is the
	 * compiler's, whose words the submission controls: none of them can
	 * pass for cglab's verdict (the report's one-line formats take this
	 * line, and the first error after it, report.h).
	 */
	int used = why[0] ? snprintf(msg, msglen, "%s\n", why)
	                  : snprintf(msg, msglen, "the compiler failed (status %d); its messages:\n",
	                             status);
	if (used < 0 || (size_t)used >= msglen)
		used = 0;
	compile_filter(out, got, name, file, msg + used, msglen - (size_t)used);
	if (!why[0] && !msg[used]) {
		snprintf(msg, msglen, "the compiler failed (status %d) without a message about %s\n",
		         status, file);
	}
	return false;
}

bool compile_submission(const CompileJob *job, const char *file, const char *dir, char *msg,
                        size_t msglen)
{
	char build[PATH_LEN / 2], built[PATH_LEN], program[PATH_LEN];
	snprintf(build, sizeof build, "%s/build", dir);
	if (mkdir(build, 0700) != 0) {
		snprintf(msg, msglen, "cannot make %s: %s\n", build, strerror(errno));
		return false;
	}
	bool ok = compile_in(job, file, build, msg, msglen);
	snprintf(built, sizeof built, "%s/program", build);
	snprintf(program, sizeof program, "%s/program", dir);
	if (ok && !scratch_copy(built, program, 0755, COMPILE_FSIZE)) {
		snprintf(msg, msglen, "cannot take the compiled program from %s: %s\n", build,
		         strerror(errno));
		ok = false;
	}
	scratch_remove(build);
	return ok;
}
