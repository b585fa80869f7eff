#include <string.h>

#include "check/escape.h"
#include "check/report.h"

/* Each class's verdict: the number of its cases and of those that passed. */
typedef struct {
	int total, passed;
	int first_fail;  /* the index of its first failing case, or -1 */
} ClassTally;

static void tally(const CheckKind *kind, const FileResult *fr, ClassTally *t)
{
	for (int c = 0; c < kind->nclasses; c++)
		t[c] = (ClassTally){0, 0, -1};
	for (int k = 0; k < fr->total; k++)
		for (int c = 0; c < kind->nclasses; c++) {
			if (!(fr->cases[k].classes & (1u << c)))
				continue;
			t[c].total++;
			if (fr->cases[k].pass)
				t[c].passed++;
			else if (t[c].first_fail < 0)
				t[c].first_fail = k;
		}
}

/* The cases a pattern is sought in: every one, or (judged_only) those that ran to the end. */
static bool considered(const CaseResult *c, bool judged_only)
{
	return c->judged || !judged_only;
}

/* True when the failing cases considered are exactly those of the classes in set. */
static bool failures_are(const FileResult *fr, unsigned set, bool judged_only)
{
	for (int k = 0; k < fr->total; k++)
		if (considered(&fr->cases[k], judged_only) &&
		    !fr->cases[k].pass != ((fr->cases[k].classes & set) != 0))
			return false;
	return true;
}

/* The pattern of the failures considered: their one fault, or the fewest whole classes. */
static void pattern(const CheckKind *kind, const FileResult *fr, bool judged_only, char *buf,
                    size_t len)
{
	buf[0] = 0;
	const char *fault = NULL;
	bool one_fault = true;
	int failed = 0, total = 0;
	for (int k = 0; k < fr->total; k++) {
		const CaseResult *c = &fr->cases[k];
		if (!considered(c, judged_only))
			continue;
		total++;
		if (c->pass)
			continue;
		failed++;
		if (!c->fault || (fault && strcmp(fault, c->fault)))
			one_fault = false;
		fault = c->fault ? c->fault : fault;
	}
	if (failed == 0)
		return;
	if (one_fault && fault) {
		snprintf(buf, len, "%s", fault);
		return;
	}
	if (failed == total)
		return; /* every class fails: no class explains it */
	/* The classes whose every case failed; then the fewest whose union is the failures. */
	int whole[CHECK_MAX_CLASSES], nwhole = 0;
	ClassTally t[CHECK_MAX_CLASSES];
	tally(kind, fr, t);
	for (int c = 0; c < kind->nclasses; c++)
		if (t[c].total > 0 && t[c].passed == 0)
			whole[nwhole++] = c;
	for (int size = 1; size <= 3; size++)
		for (unsigned pick = 0; pick < (1u << nwhole); pick++) {
			if (__builtin_popcount(pick) != size)
				continue;
			unsigned set = 0;
			for (int i = 0; i < nwhole; i++)
				if (pick & (1u << i))
					set |= 1u << whole[i];
			if (!failures_are(fr, set, judged_only))
				continue;
			size_t used = 0;
			for (int i = 0; i < nwhole; i++)
				if (pick & (1u << i)) {
					int n = snprintf(buf + used, len - used, "%s%s", used ? "; " : "",
					                 kind->classes[whole[i]].diagnosis);
					if (n < 0 || (size_t)n >= len - used) {
						buf[0] = 0;
						return;
					}
					used += (size_t)n;
				}
			return;
		}
}

/* Appends ", 12" (or " and 12" for the last) for case k, the i-th of n. */
static void list_case(char *buf, size_t len, int k, int i, int n)
{
	size_t used = strlen(buf);
	snprintf(buf + used, len - used, "%s%d", i == 0 ? "" : i == n - 1 ? " and " : ", ", k + 1);
}

void report_diagnosis(const CheckKind *kind, const FileResult *fr, char *buf, size_t len)
{
	int wrong = 0, unfinished = 0, last = -1;
	for (int k = 0; k < fr->total; k++)
		if (!fr->cases[k].pass) {
			wrong += fr->cases[k].judged;
			unfinished += !fr->cases[k].judged;
			last = fr->cases[k].judged ? last : k;
		}
	if (wrong == 0 || unfinished == 0) {
		pattern(kind, fr, false, buf, len);
		return;
	}
	/* Both: the pixels' pattern, then what did not finish, which says nothing of them. */
	pattern(kind, fr, true, buf, len);
	if (!buf[0])
		return;
	size_t used = strlen(buf);
	if (unfinished == 1) {
		snprintf(buf + used, len - used, "; besides, case %d did not finish: %s", last + 1,
		         fr->cases[last].what);
		return;
	}
	snprintf(buf + used, len - used, "; besides, cases ");
	for (int k = 0, i = 0; k < fr->total; k++)
		if (!fr->cases[k].pass && !fr->cases[k].judged)
			list_case(buf, len, k, i++, unfinished);
	used = strlen(buf);
	snprintf(buf + used, len - used, " did not finish (each listed above)");
}

/* The start of msg's first line that reads as an error (its first line if none does). */
static const char *error_line(const char *msg)
{
	static const char *const marks[] = {": error:", ": fatal error:", "undefined reference",
	                                    "error"};
	const char *at = NULL;
	for (size_t i = 0; i < sizeof marks / sizeof *marks && !at; i++)
		at = strstr(msg, marks[i]);
	if (!at)
		at = msg;
	while (at > msg && at[-1] != '\n')
		at--;
	return at;
}

void report_first_error(const char *msg, char *line, size_t len)
{
	if (strncmp(msg, "the compiler ", 13)) {
		const char *at = error_line(msg);
		snprintf(line, len, "%.*s", (int)strcspn(at, "\n"), at);
		return;
	}
	int head = (int)strcspn(msg, "\n");
	const char *rest = msg[head] ? msg + head + 1 : "";
	if (head > 0 && msg[head - 1] == ':' && *rest) {
		const char *at = error_line(rest);
		snprintf(line, len, "%.*s %.*s", head, msg, (int)strcspn(at, "\n"), at);
	} else {
		snprintf(line, len, "%.*s", head, msg);
	}
}

/* A CSV field, quoted when it needs to be; its bytes as escape.h's ESCAPE_CSV. */
static void csv_field(FILE *out, const char *s)
{
	bool quote = strpbrk(s, ",\"\n\r") != NULL;
	if (quote)
		fputc('"', out);
	escape_put(out, s, ESCAPE_CSV);
	if (quote)
		fputc('"', out);
}

/* A JSON string. */
static void json_string(FILE *out, const char *s)
{
	fputc('"', out);
	escape_put(out, s, ESCAPE_JSON);
	fputc('"', out);
}

/* The sandbox column: what ran the students' code (an unusual one in full). */
static const char *sandbox_name(const ReportStyle *s, char *buf, size_t len)
{
	if (s->unsafe)
		return "none (--unsafe)";
	if (!s->other_bwrap)
		return "bwrap";
	snprintf(buf, len, "CGLAB_BWRAP=%s", s->other_bwrap);
	return buf;
}

void report_header(FILE *out, const ReportStyle *s)
{
	if (s->format == FORMAT_CSV) {
		fputs("file,passed,total,first_failure,checked_as", out);
		for (int c = 0; c < s->kind->nclasses; c++) {
			fputc(',', out);
			csv_field(out, s->kind->classes[c].name);
		}
		fputs(",diagnosis,seed,sandbox,same_as\n", out);
	} else if (s->format == FORMAT_TEXT) {
		fprintf(out, "seed %llu (cglab --check ... --seed %llu draws the same cases)%s",
		        (unsigned long long)s->seed, (unsigned long long)s->seed,
		        s->unsafe ? "; UNSAFE: no sandbox (--unsafe)" : "");
		if (!s->unsafe && s->other_bwrap) {
			fputs("; the sandbox is what CGLAB_BWRAP=", out);
			escape_put(out, s->other_bwrap, ESCAPE_LINE);
			fputs(" builds, not bwrap", out);
		}
		fputc('\n', out);
	}
}

/* The first failure, "case K of N: desc, what", or "". */
static void first_failure(const FileResult *fr, char *buf, size_t len)
{
	buf[0] = 0;
	for (int k = 0; k < fr->total && fr->cases; k++)
		if (!fr->cases[k].pass) {
			snprintf(buf, len, "case %d of %d: %s, %s", k + 1, fr->total, fr->cases[k].desc,
			         fr->cases[k].what);
			return;
		}
}

/* The same_as column: the names separated by "; ", the field quoted when one needs it. */
static void csv_same_as(FILE *out, const CopyNote *copies)
{
	bool quote = false;
	for (const CopyNote *c = copies; c && c->file; c++)
		quote |= strpbrk(c->file, ",\"\n\r") != NULL;
	if (quote)
		fputc('"', out);
	for (const CopyNote *c = copies; c && c->file; c++) {
		fputs(c == copies ? "" : "; ", out);
		escape_put(out, c->file, ESCAPE_CSV);
		if (!c->same)
			fprintf(out, " (%d token%s apart)", c->apart, c->apart == 1 ? "" : "s");
	}
	if (quote)
		fputc('"', out);
}

static void csv_file(FILE *out, const ReportStyle *s, const FileResult *fr, const char *diag)
{
	char first[700], err[700];
	first_failure(fr, first, sizeof first);
	if (fr->status == 2) {
		char line[600];
		report_first_error(fr->error, line, sizeof line);
		snprintf(err, sizeof err, "%s%s", fr->compile_error ? "does not compile: " : "", line);
	}
	csv_field(out, fr->file);
	fprintf(out, ",%d,%d,", fr->passed, fr->total);
	csv_field(out, fr->status == 2 ? err : first);
	fputc(',', out);
	csv_field(out, fr->checked_as && fr->status != 2 ? fr->checked_as : "");
	ClassTally t[CHECK_MAX_CLASSES];
	if (fr->status != 2)
		tally(s->kind, fr, t);
	for (int c = 0; c < s->kind->nclasses; c++)
		fputs(fr->status == 2 || t[c].total == 0 ? ","
		      : t[c].passed == t[c].total ? ",pass" : ",fail", out);
	fputc(',', out);
	csv_field(out, diag);
	char name[600];
	fprintf(out, ",%llu,", (unsigned long long)s->seed);
	csv_field(out, sandbox_name(s, name, sizeof name));
	fputc(',', out);
	csv_same_as(out, fr->copies);
	fputc('\n', out);
}

static void json_file(FILE *out, const ReportStyle *s, const FileResult *fr, const char *diag)
{
	fputs("{\"file\": ", out);
	json_string(out, fr->file);
	fprintf(out, ", \"status\": \"%s\"", fr->status == 0 ? "pass" : fr->status == 1 ? "fail"
	                                                                            : "error");
	if (fr->status == 2) {
		fputs(", \"error\": ", out);
		json_string(out, fr->error);
	}
	fprintf(out, ", \"passed\": %d, \"total\": %d, \"checked_as\": ", fr->passed, fr->total);
	if (fr->checked_as && fr->status != 2)
		json_string(out, fr->checked_as);
	else
		fputs("null", out);
	fputs(", \"classes\": [", out);
	ClassTally t[CHECK_MAX_CLASSES];
	if (fr->status != 2)
		tally(s->kind, fr, t);
	for (int c = 0; c < s->kind->nclasses && fr->status != 2; c++) {
		fprintf(out, "%s{\"name\": ", c ? ", " : "");
		json_string(out, s->kind->classes[c].name);
		fprintf(out, ", \"passed\": %d, \"total\": %d, \"first_failure\": ", t[c].passed,
		        t[c].total);
		if (t[c].first_fail >= 0)
			fprintf(out, "%d", t[c].first_fail + 1);
		else
			fputs("null", out);
		fputc('}', out);
	}
	fputs("], \"diagnosis\": ", out);
	json_string(out, diag);
	fprintf(out, ", \"ties\": %d, \"cases\": [", fr->ties);
	for (int k = 0; k < fr->total && fr->status != 2; k++) {
		const CaseResult *c = &fr->cases[k];
		fprintf(out, "%s{\"case\": %d, \"desc\": ", k ? ", " : "", k + 1);
		json_string(out, c->desc);
		fprintf(out, ", \"pass\": %s, \"message\": ", c->pass ? "true" : "false");
		json_string(out, c->what);
		fputc('}', out);
	}
	fprintf(out, "], \"seed\": %llu, \"sandbox\": ", (unsigned long long)s->seed);
	char name[600];
	json_string(out, sandbox_name(s, name, sizeof name));
	fputs(", \"same_as\": [", out);
	for (const CopyNote *c = fr->copies; c && c->file; c++) {
		fputs(c == fr->copies ? "{\"file\": " : ", {\"file\": ", out);
		json_string(out, c->file);
		fprintf(out, ", \"same\": %s, \"apart\": %d}", c->same ? "true" : "false", c->apart);
	}
	fputs("]}", out);
}

/* A file not checked, on err: its name and what stopped it, escaped. */
static void report_error(FILE *err, const FileResult *fr)
{
	fputs("cglab: --check: ", err);
	escape_put(err, fr->file, ESCAPE_LINE);
	fputs(fr->compile_error ? " does not compile:\n" : ": ", err);
	escape_put(err, fr->error, ESCAPE_LINES);
	if (!fr->compile_error)
		fputc('\n', err);
}

/*
 * The text's lines naming the files that are the same program, then those
 * that are nearly, each name escaped.
 */
static void text_same_as(FILE *out, const char *p, const char *sep, const CopyNote *copies)
{
	for (int same = 1; same >= 0; same--) {
		int n = 0;
		for (const CopyNote *c = copies; c->file; c++) {
			if (c->same != same)
				continue;
			if (n++ == 0)
				fprintf(out, "%s%s%s", p, sep, same ? "same program as "
				                                    : "nearly the same program as ");
			else
				fputs(", ", out);
			escape_put(out, c->file, ESCAPE_LINE);
			if (!same)
				fprintf(out, " (%d token%s apart)", c->apart, c->apart == 1 ? "" : "s");
		}
		if (n > 0)
			fputs(same ? " (the same tokens, layout, comments, names and strings set aside: "
			             "was it copied?)\n"
			           : " (a few tokens added or removed, names set aside: was it copied?)\n",
			      out);
	}
}

static void text_file(FILE *out, FILE *err, const ReportStyle *s, const FileResult *fr,
                      const char *diag)
{
	char name[1024];
	escape_str(fr->file, ESCAPE_LINE, name, sizeof name);
	const char *p = s->prefix ? name : "", *sep = s->prefix ? ": " : "";
	const char *unsafe = s->unsafe ? " [UNSAFE: no sandbox]" : "";
	if (fr->copies)
		text_same_as(out, p, sep, fr->copies);
	if (fr->status == 2) {
		report_error(err, fr);
		return;
	}
	char first[700];
	first_failure(fr, first, sizeof first);
	if (fr->status == 0) {
		fprintf(out, "%s%sPASS %d/%d cases%s\n", p, sep, fr->passed, fr->total, unsafe);
	} else {
		fprintf(out, "%s%sFAIL %s%s\n", p, sep, first, unsafe);
		fprintf(out, "%s%s%d of %d cases passed\n", p, sep, fr->passed, fr->total);
	}
	if (fr->checked_as)
		fprintf(out, "%s%schecked as: %s\n", p, sep, fr->checked_as);
	if (fr->status == 1 && s->kind->nclasses > 0) {
		ClassTally t[CHECK_MAX_CLASSES];
		tally(s->kind, fr, t);
		for (int c = 0; c < s->kind->nclasses; c++) {
			if (t[c].total == 0)
				continue;
			fprintf(out, "%s%s  %-4s %-12s %2d/%-2d", p, sep, t[c].passed == t[c].total
			        ? "pass" : "FAIL", s->kind->classes[c].name, t[c].passed, t[c].total);
			if (t[c].first_fail >= 0) {
				const CaseResult *f = &fr->cases[t[c].first_fail];
				fprintf(out, "  first: case %d, %s, %s", t[c].first_fail + 1, f->desc, f->what);
			}
			fputc('\n', out);
		}
		/* Every case that did not finish, unless a class line above shows it. */
		for (int k = 0; k < fr->total; k++) {
			const CaseResult *f = &fr->cases[k];
			bool shown = false;
			for (int c = 0; c < s->kind->nclasses && !shown; c++)
				shown = t[c].total > 0 && t[c].first_fail == k;
			if (!f->pass && !f->judged && !shown)
				fprintf(out, "%s%s  did not finish: case %d, %s, %s\n", p, sep, k + 1, f->desc,
				        f->what);
		}
	}
	if (diag[0])
		fprintf(out, "%s%sdiagnosis: %s\n", p, sep, diag);
	if (fr->ties > 0)
		fprintf(out, "%s%stie: either pixel is right: %d step%s took the other pixel of a tie, "
		        "accepted (first: %s; --strict refuses them)\n", p, sep, fr->ties,
		        fr->ties == 1 ? "" : "s", fr->tie_first);
	if (fr->note[0])
		fprintf(out, "%s%s%s\n", p, sep, fr->note);
}

void report_file(FILE *out, FILE *err, const ReportStyle *s, const FileResult *fr)
{
	char diag[600] = "";
	if (fr->status == 1)
		report_diagnosis(s->kind, fr, diag, sizeof diag);
	if (s->format == FORMAT_CSV)
		csv_file(out, s, fr, diag);
	else if (s->format == FORMAT_JSON)
		json_file(out, s, fr, diag);
	else
		text_file(out, err, s, fr, diag);
	if (s->format != FORMAT_TEXT && fr->status == 2 && !fr->compile_error)
		report_error(err, fr);
}
