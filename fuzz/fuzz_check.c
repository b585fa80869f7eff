/*
 * libFuzzer target: everything cglab --check's parent reads from a case's
 * program, and every judge.  An input is one file's battery: a header,
 * then the runs of some of its cases, each the bytes its program wrote on
 * fd 3, cut in the chunks the pipe gave, and how it ended.  They go through
 * the parser (records.h), the exit paths (outcome.h), the judges of the
 * kind (verdict.h) and the report in every format (report.h), as
 * run_case and check.c take them; ASan and UBSan report any fault.
 *
 * Input (bytes; a short input reads as zeros):
 *   kind      index into check_kinds, the one list of kinds (kindlist.c), mod
 *             their number
 *   flags     bit 0 --strict, bit 1 --conn 8, bits 2-4 --algo (mod 5),
 *             bits 5-6 the format (mod 3), bit 7 several files (prefixed lines)
 *   seed      the run's seed (0: the battery as listed)
 *   cap       the plots a case may make (0: the kind's own cap)
 *   then runs, each:
 *     case    the case's index (mod the battery); a case already run is skipped
 *     end     bits 0-1 how it ended: 0 exited, 1 killed by a signal, 2 no end of
 *             the stream by the deadline, 3 bwrap's exit status 128 + signal;
 *             bit 2 the wait's own deadline killed it too; bit 3 --unsafe;
 *             bit 4 the stream is binary: 12 bytes a plot (x, y, colour), each
 *             coordinate near the canvas or at the ends of int (as in
 *             fuzz_raster.c), written out as the driver's records, then an E
 *     code    the exit status or the signal's number
 *     chunk   the bytes one read returns (0: the whole stream at once)
 *     length  two bytes, little-endian: the stream's length (at most what is left)
 *     stream  what the program wrote
 * Cases without a run did not run to the end (another case's deadline).
 *
 * Built with -DFUZZ_CHECK_SEEDS it is instead the maker of the seeds
 * (fuzz/corpus/check, checked in), from the test fixtures (make
 * fuzz-seeds, tools/fuzz.sh):
 *   fuzz_check_seeds define KIND            prints KIND's driver switch (CHECK_LINE)
 *   fuzz_check_seeds make KIND CONN PROGRAM OUT
 * runs PROGRAM (a fixture linked with driver.c and recordlib.c, outside any
 * sandbox) on every case of KIND's battery at seed 0 and writes its runs,
 * as above, to OUT-1, OUT-2... each at most SEED_MAX bytes.
 */

#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check/kinds.h"
#include "check/outcome.h"
#include "check/records.h"
#include "check/report.h"
#include "check/verdict.h"

enum { HEADER = 4, RUN_HEADER = 6 };
enum { END_EXIT, END_SIGNAL, END_DEADLINE, END_BWRAP_SIGNAL };

typedef struct {
	const unsigned char *p;
	size_t n;
} In;

static unsigned byte(In *in)
{
	if (!in->n)
		return 0;
	in->n--;
	return *in->p++;
}

static uint32_t word(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* A coordinate: mostly near the canvas, sometimes anywhere in int or at its ends. */
static int coord(uint32_t v)
{
	switch (v & 3) {
	case 0: return (int)(v >> 2) % 700 - 30;
	case 1: return (int)(int32_t)v;
	case 2: return (v & 4) ? INT_MAX - (int)((v >> 3) & 7) : INT_MIN + (int)((v >> 3) & 7);
	default: return (int)((int32_t)v >> 12);
	}
}

/* A binary stream as the driver's records: a P for every 12 bytes, then E. */
static char *records_of(const unsigned char *bin, size_t n, size_t *len)
{
	size_t cap = (n / 12 + 1) * 40, used = 0;
	char *text = malloc(cap);
	if (!text)
		return NULL;
	for (size_t i = 0; i + 12 <= n; i += 12)
		used += (size_t)snprintf(text + used, cap - used, "P %d %d %d\n", coord(word(bin + i)),
		                         coord(word(bin + i + 4)), (int)word(bin + i + 8) % 32);
	used += (size_t)snprintf(text + used, cap - used, "E %zu\n", n);
	*len = used;
	return text;
}

/*
 * One run, as run_case's read_records and run_outcome take it: the stream
 * fed chunk by chunk until its end, the deadline, the cap or garbage (then
 * the parent kills the program: its status is SIGKILL's), then the status.
 */
static void take_run(In *in, size_t cap, RunResult *r)
{
	unsigned end = byte(in), code = byte(in), chunk = byte(in);
	size_t len = byte(in);
	len |= (size_t)byte(in) << 8;
	len = len < in->n ? len : in->n;
	const char *stream = (const char *)in->p;
	in->p += len;
	in->n -= len;
	char *text = NULL;
	if (end & 16 && (text = records_of((const unsigned char *)stream, len, &len)))
		stream = text;

	RecordParser p;
	record_parser_init(&p, cap);
	bool reading = true;
	for (size_t off = 0; off < len && reading;) {
		size_t m = chunk && chunk < len - off ? chunk : len - off;
		reading = record_feed(&p, r, stream + off, m) && !r->garbled;
		off += m;
	}
	bool deadline = reading && (end & 3) == END_DEADLINE;
	if (deadline)
		r->timed_out = !r->returned;
	else if (reading)
		record_finish(&p, r);
	/* Linux's wait status: an exit is its status times 256, a signal its number. */
	int status = (int)(code & 0xff) << 8;
	if (!reading || deadline)
		status = SIGKILL;
	else if ((end & 3) == END_SIGNAL)
		status = (int)(code & 0x7f);
	else if ((end & 3) == END_BWRAP_SIGNAL)
		status = (int)(128 + code % 64) << 8;
	run_outcome(r, status, end & 4, end & 8);
	free(text);
}

static FILE *sink;

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
	if (!sink && !(sink = fopen("/dev/null", "w")))
		return 0;
	In in = {data, size};
	const CheckKind *kind = check_kinds[byte(&in) % (unsigned)check_nkinds];
	unsigned flags = byte(&in);
	CheckState st = {.algo = (CheckAlgo)((flags >> 2 & 7) % CHECK_NALGOS),
	                 .conn = flags & 2 ? 8 : 4, .strict = flags & 1};
	st.seed = byte(&in);
	size_t cap = byte(&in);
	cap = cap ? cap : kind->max_plots;
	int n = kind->ncases;
	FileResult *fr = calloc(1, sizeof *fr);
	RunResult *runs = calloc((size_t)n, sizeof *runs);
	const RunResult **ran = calloc((size_t)n, sizeof *ran);
	bool *taken = calloc((size_t)n, sizeof *taken);
	if (fr)
		fr->cases = calloc((size_t)n, sizeof *fr->cases);
	if (!fr || !fr->cases || !runs || !ran || !taken)
		goto out;
	fr->file = "submission.c";
	fr->total = n;
	for (int k = 0; k < n; k++) {
		snprintf(fr->cases[k].desc, sizeof fr->cases[k].desc, "case %d", k + 1);
		fr->cases[k].classes = kind->classes_of ? kind->classes_of(k, &st) : 0;
		snprintf(fr->cases[k].what, sizeof fr->cases[k].what, "not run");
	}
	while (in.n >= RUN_HEADER) {
		int k = (int)(byte(&in) % (unsigned)n);
		RunResult scratch = {0};
		RunResult *r = taken[k] ? &scratch : &runs[k];
		take_run(&in, cap, r);
		if (r == &scratch) {
			run_result_free(&scratch);
			continue;
		}
		taken[k] = true;
		run_failure(kind, r, fr->cases[k].what, sizeof fr->cases[k].what);
		if (!fr->cases[k].what[0])
			ran[k] = r;
	}
	StudentRun *shown = NULL;
	verdicts(kind, &st, ran, fr, kind->show ? &shown : NULL);
	studentrun_free(shown);
	ReportStyle style = {kind, (Format)((flags >> 5 & 3) % 3), flags & 0x80, st.seed, false,
	                     NULL};
	report_header(sink, &style);
	report_file(sink, sink, &style, fr);
out:
	for (int k = 0; runs && k < n; k++)
		run_result_free(&runs[k]);
	if (fr)
		free(fr->cases);
	free(fr);
	free(runs);
	free(ran);
	free(taken);
	return 0;
}

#ifdef FUZZ_CHECK_SEEDS
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

enum { SEED_MAX = 4000, CASE_WALL_MS = 2000 };

static void put(unsigned char *buf, size_t *n, unsigned v)
{
	buf[(*n)++] = (unsigned char)v;
}

static int64_t now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (int64_t)ts.tv_sec * 1000 + ts.tv_nsec / 1000000;
}

static const CheckKind *kind_named(const char *name, unsigned *index)
{
	for (int i = 0; i < check_nkinds; i++)
		if (!strcmp(check_kinds[i]->name, name)) {
			*index = (unsigned)i;
			return check_kinds[i];
		}
	fprintf(stderr, "fuzz_check_seeds: no kind %s\n", name);
	exit(2);
}

/* Runs program on case k in dir; its stream into out (at most max), its end as the input's. */
static size_t run_program(const char *program, const char *dir, CheckCase *c, unsigned char *out,
                          size_t max, unsigned *end, unsigned *code)
{
	int fds[2];
	if (pipe(fds) != 0)
		exit(2);
	pid_t pid = fork();
	if (pid == 0) {
		int null = open("/dev/null", O_RDWR);
		dup2(null, 0);
		dup2(null, 1);
		dup2(null, 2);
		dup2(fds[1], 3);
		if (chdir(dir) != 0)
			_exit(126);
		struct rlimit cpu = {2, 2};
		setrlimit(RLIMIT_CPU, &cpu);
		c->argv[0] = (char *)program;
		execv(program, c->argv);
		_exit(127);
	}
	close(fds[1]);
	size_t n = 0;
	int64_t deadline = now_ms() + CASE_WALL_MS;
	bool eof = false;
	while (!eof && now_ms() < deadline) {
		struct pollfd pfd = {fds[0], POLLIN, 0};
		if (poll(&pfd, 1, (int)(deadline - now_ms())) <= 0)
			continue;
		unsigned char buf[4096];
		ssize_t k = read(fds[0], buf, sizeof buf);
		if (k < 0 && errno == EINTR)
			continue;
		eof = k <= 0;
		for (ssize_t i = 0; i < k && n < max; i++)
			out[n++] = buf[i];
	}
	close(fds[0]);
	if (!eof)
		kill(pid, SIGKILL);
	int status;
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	*end = !eof ? END_DEADLINE : WIFSIGNALED(status) ? END_SIGNAL : END_EXIT;
	*code = WIFSIGNALED(status) ? (unsigned)WTERMSIG(status) : (unsigned)WEXITSTATUS(status);
	return n;
}

static void write_seed(const char *out, int part, const unsigned char *buf, size_t n)
{
	char path[600];
	snprintf(path, sizeof path, "%s-%d", out, part);
	FILE *f = fopen(path, "wb");
	if (!f || fwrite(buf, 1, n, f) != n || fclose(f) != 0) {
		fprintf(stderr, "fuzz_check_seeds: cannot write %s\n", path);
		exit(2);
	}
}

int main(int argc, char **argv)
{
	unsigned index;
	if (argc == 3 && !strcmp(argv[1], "define")) {
		printf("%s\n", kind_named(argv[2], &index)->define);
		return 0;
	}
	if (argc != 6 || strcmp(argv[1], "make")) {
		fprintf(stderr, "usage: fuzz_check_seeds define KIND | make KIND CONN PROGRAM OUT\n");
		return 2;
	}
	const CheckKind *kind = kind_named(argv[2], &index);
	CheckState st = {.conn = atoi(argv[3]) == 8 ? 8 : 4};
	static unsigned char seed[SEED_MAX], stream[SEED_MAX];
	size_t used = 0;
	int part = 1;
	for (int k = 0; k < kind->ncases; k++) {
		char dir[] = "/tmp/fuzz-check-seed-XXXXXX", file[64];
		CheckCase c;
		memset(&c, 0, sizeof c);
		if (!mkdtemp(dir) || !kind->prepare(k, &st, dir, &c))
			return 2;
		unsigned end, code;
		size_t n = run_program(argv[4], dir, &c, stream, SEED_MAX - HEADER - RUN_HEADER, &end,
		                       &code);
		snprintf(file, sizeof file, "%s/canvas", dir);
		remove(file);
		rmdir(dir);
		if (used && used + RUN_HEADER + n > SEED_MAX) {
			write_seed(argv[5], part++, seed, used);
			used = 0;
		}
		if (!used) {
			put(seed, &used, index);
			put(seed, &used, st.conn == 8 ? 2 : 0);
			put(seed, &used, 0);
			put(seed, &used, 0);
		}
		put(seed, &used, (unsigned)k);
		put(seed, &used, end);
		put(seed, &used, code);
		put(seed, &used, 0);
		put(seed, &used, (unsigned)(n & 0xff));
		put(seed, &used, (unsigned)(n >> 8));
		memcpy(seed + used, stream, n);
		used += n;
	}
	if (used)
		write_seed(argv[5], part, seed, used);
	return 0;
}
#endif
