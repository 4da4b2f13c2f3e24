/* SPDX-License-Identifier: MIT */
/* A host program embedding the *installed* library (tests/install/check_install.sh): one
 * lf_init, two sessions with different springs run their leaps in two threads at once,
 * and each result must equal the same leap run alone; then the buffer writers and a bad
 * input (the library's message, the program goes on). Usage: embed_threads PAPER_INI */
#include <leapflap/leapflap.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

typedef struct job {
    lf_session *s;
    char *json;
    lf_status st;
    lf_error err;
} job;

static void *work(void *p)
{
    job *j = p;
    j->st = lf_session_leap(j->s, &j->json, NULL, NULL, &j->err);
    return NULL;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: embed_threads PAPER_INI\n");
        return 2;
    }
    lf_init();
    const char *sets[2] = {"spring.stiffness_Nm_per_radian=1.5",
                           "spring.stiffness_Nm_per_radian=2.5"};
    job jobs[2];
    char *alone[2];
    for (int k = 0; k < 2; k++) {
        memset(&jobs[k], 0, sizeof jobs[k]);
        if (lf_session_create(argv[1], &jobs[k].s, &jobs[k].err) != LF_OK ||
            lf_session_set(jobs[k].s, sets[k], &jobs[k].err) != LF_OK ||
            lf_session_leap(jobs[k].s, &alone[k], NULL, NULL, &jobs[k].err) != LF_OK) {
            fprintf(stderr, "embed_threads: %s\n", jobs[k].err.msg);
            return 1;
        }
    }
    pthread_t th[2];
    for (int k = 0; k < 2; k++) {
        if (pthread_create(&th[k], NULL, work, &jobs[k]) != 0) {
            fprintf(stderr, "embed_threads: pthread_create failed\n");
            return 1;
        }
    }
    int bad = 0;
    for (int k = 0; k < 2; k++) {
        pthread_join(th[k], NULL);
        if (jobs[k].st != LF_OK || strcmp(jobs[k].json, alone[k]) != 0) {
            fprintf(stderr, "embed_threads: thread %d differs from the serial run (%s)\n", k,
                    jobs[k].err.msg);
            bad = 1;
        }
    }
    if (!bad && strcmp(alone[0], alone[1]) == 0) {
        fprintf(stderr, "embed_threads: the two springs gave the same leap\n");
        bad = 1;
    }
    /* the buffer writer and a bad value: the message, and the session still works */
    char *dump = NULL;
    lf_error err;
    lf_error_clear(&err);
    if (!bad && (lf_session_config_dump(jobs[0].s, &dump, &err) != LF_OK ||
                 strstr(dump, "stiffness_Nm_per_radian = 1.5") == NULL)) {
        fprintf(stderr, "embed_threads: config dump: %s\n", err.msg);
        bad = 1;
    }
    lf_status st = lf_session_set(jobs[0].s, "spring.stiffness_Nm_per_radian=-1", &err);
    if (!bad && (st != LF_EINVAL || strstr(err.msg, "(0, 10000]") == NULL)) {
        fprintf(stderr, "embed_threads: a bad value gave status %d, '%s'\n", (int)st, err.msg);
        bad = 1;
    }
    char *again = NULL;
    if (!bad && (lf_session_leap(jobs[0].s, &again, NULL, NULL, &err) != LF_OK ||
                 strcmp(again, alone[0]) != 0)) {
        fprintf(stderr, "embed_threads: the session changed after a refused value\n");
        bad = 1;
    }
    lf_free(again);
    lf_free(dump);
    for (int k = 0; k < 2; k++) {
        lf_free(jobs[k].json);
        lf_free(alone[k]);
        lf_session_free(jobs[k].s);
    }
    if (!bad) {
        printf("embed_threads: two sessions in two threads equal their serial runs\n");
    }
    return bad;
}
