/*
 * scenario_json.c -- the strict reader of phf-scenario/1 documents
 * (/work/shared/FORMATS.md), on top of cJSON.
 *
 * Strict: unknown and duplicate keys, missing required keys, wrong types,
 * non-finite numbers (cJSON turns 1e999 into inf), out-of-range values and
 * more entries than the build's capacities are errors, reported once, as
 * "json.path: reason".
 */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <cJSON.h>
#include "cli.h"

#define PATH_MAX_LEN 256
/* Integers the JSON number type holds exactly: |n| <= 2^53. */
#define EXACT_INT_MAX 9007199254740992.0

typedef struct reader {
    char *err;
    size_t cap;
} reader;

/* buf was cut to fit its buffer: drop a UTF-8 sequence the cut split at its
 * end, so that what is printed stays UTF-8 (the Python reader's _cut does
 * the same to its messages). */
static void utf8_trim(char *buf)
{
    size_t n = strlen(buf), i = n;
    unsigned char lead;
    size_t need;
    while (i > 0 && n - i < 3 && ((unsigned char)buf[i - 1] & 0xC0) == 0x80)
        --i;
    if (i == 0)
        return;
    lead = (unsigned char)buf[i - 1];
    need = lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
    if (lead >= 0xC0 && n - (i - 1) < need)
        buf[i - 1] = '\0';
}

static int fail(reader *rd, const char *path, const char *fmt, ...)
{
    va_list ap;
    int n = snprintf(rd->err, rd->cap, "%s: ", path[0] ? path : "(document)"), m;
    if (n < 0 || (size_t)n >= rd->cap) {
        utf8_trim(rd->err);
        return -1;
    }
    va_start(ap, fmt);
    m = vsnprintf(rd->err + n, rd->cap - (size_t)n, fmt, ap);
    va_end(ap);
    if (m >= 0 && (size_t)m >= rd->cap - (size_t)n)
        utf8_trim(rd->err);
    return -1;
}

/* Room for one number in a message. */
#define NUM_MAX 32

/* v for a human: the shortest %.Ng (N <= 17) that reads back as v, so the
 * user's 0.6 is shown as 0.6, not 0.59999999999999998; like Python's repr,
 * without an exponent below 1e16 (80, not 8e+01).  (The plan document keeps
 * %.17g; doc/FORMATS.md.)  The Python reader's _g says the same. */
static const char *num(char buf[NUM_MAX], double v)
{
    const char *e;
    int p;
    for (p = 1; p <= 17; p++) {
        double back;
        snprintf(buf, NUM_MAX, "%.*g", p, v);
        back = strtod(buf, NULL);
        if (!(back < v) && !(back > v))
            break;
    }
    e = strchr(buf, 'e');
    if (e != NULL && e[1] == '+' && atoi(e + 2) < 16)
        snprintf(buf, NUM_MAX, "%.*g", atoi(e + 2) + 1, v);
    return buf;
}

/* path.key (or key at the top level). */
/* (Paths longer than PATH_MAX_LEN are cut: they only name the place.) */
static void path_key(char *buf, const char *path, const char *key)
{
    int n = snprintf(buf, PATH_MAX_LEN, "%s%s%s", path, path[0] ? "." : "", key);
    if (n < 0)
        buf[0] = '\0';
    else if (n >= PATH_MAX_LEN)
        utf8_trim(buf);
}

static void path_index(char *buf, const char *path, int i)
{
    int n = snprintf(buf, PATH_MAX_LEN, "%s[%d]", path, i);
    if (n < 0)
        buf[0] = '\0';
    else if (n >= PATH_MAX_LEN)
        utf8_trim(buf);
}

static const char *type_name(const cJSON *it)
{
    if (cJSON_IsNumber(it)) return "a number";
    if (cJSON_IsString(it)) return "a string";
    if (cJSON_IsBool(it)) return "a boolean";
    if (cJSON_IsNull(it)) return "null";
    if (cJSON_IsArray(it)) return "an array";
    if (cJSON_IsObject(it)) return "an object";
    return "an invalid value";
}

/* Duplicate keys anywhere in the tree (cJSON keeps both). */
static int check_duplicates(reader *rd, const cJSON *it, const char *path, int depth)
{
    const cJSON *c, *d;
    char sub[PATH_MAX_LEN];
    int i = 0;
    if (depth > 64)
        return fail(rd, path, "nested too deeply");
    for (c = it->child; c != NULL; c = c->next, i++) {
        if (cJSON_IsObject(it)) {
            for (d = it->child; d != c; d = d->next)
                if (strcmp(d->string, c->string) == 0) {
                    path_key(sub, path, c->string);
                    return fail(rd, sub, "duplicate key");
                }
            path_key(sub, path, c->string);
        } else {
            path_index(sub, path, i);
        }
        if (check_duplicates(rd, c, sub, depth + 1) != 0)
            return -1;
    }
    return 0;
}

/* Python's difflib, for the "did you mean" hint of an unknown key, step for
 * step so that the Python reader (bindings/python/phf/_scenario.py) gives the
 * same hint: SequenceMatcher(None, a, b).ratio() and get_close_matches(word,
 * allowed, n=1) (cutoff 0.6; the best ratio, a tie to the greater name).
 * Bytes are the elements, as the Python reader compares the UTF-8 bytes. */
#define HINT_MAX 64   /* no key of the format is longer than 20: 2 M / T < 0.6 beyond 64 */

/* The longest matching block of a[alo..ahi) and b[blo..bhi): earliest in a,
 * then earliest in b (SequenceMatcher.find_longest_match, no junk). */
static int longest_match(const char *a, int alo, int ahi, const char *b, int blo, int bhi, int *bi, int *bj)
{
    int len[2][HINT_MAX + 1], i, j, best = 0;
    memset(len, 0, sizeof len);
    *bi = alo;
    *bj = blo;
    for (i = alo; i < ahi; i++) {
        int *cur = len[(i - alo) & 1], *prev = len[(i - alo + 1) & 1];
        for (j = blo; j < bhi; j++) {
            int k = a[i] == b[j] ? (j > blo && i > alo ? prev[j - blo - 1] : 0) + 1 : 0;
            cur[j - blo] = k;
            if (k > best) {
                best = k;
                *bi = i - k + 1;
                *bj = j - k + 1;
            }
        }
    }
    return best;
}

/* Sum of the sizes of SequenceMatcher.get_matching_blocks(). */
static int matching_chars(const char *a, int alo, int ahi, const char *b, int blo, int bhi)
{
    int i, j, k = longest_match(a, alo, ahi, b, blo, bhi, &i, &j);
    if (k == 0)
        return 0;
    return k + (alo < i && blo < j ? matching_chars(a, alo, i, b, blo, j) : 0)
           + (i + k < ahi && j + k < bhi ? matching_chars(a, i + k, ahi, b, j + k, bhi) : 0);
}

/* The allowed key closest to word with a ratio >= 0.6, or NULL. */
static const char *close_match(const char *word, const char *const *allowed)
{
    const char *best = NULL;
    double best_ratio = 0.0;
    int k, lw = (int)strlen(word);
    if (lw > HINT_MAX)
        return NULL;
    for (k = 0; allowed[k] != NULL; k++) {
        int la = (int)strlen(allowed[k]);
        double ratio;
        if (la > HINT_MAX || la + lw == 0)
            continue;
        ratio = 2.0 * matching_chars(allowed[k], 0, la, word, 0, lw) / (double)(la + lw);
        if (ratio >= 0.6 && (best == NULL || ratio > best_ratio
                             || (!(ratio < best_ratio) && strcmp(allowed[k], best) > 0))) {
            best = allowed[k];
            best_ratio = ratio;
        }
    }
    return best;
}

/* obj must be an object whose keys are all in allowed[] (NULL-terminated). */
static int check_object(reader *rd, const cJSON *obj, const char *path, const char *const *allowed)
{
    const cJSON *c;
    char sub[PATH_MAX_LEN];
    if (!cJSON_IsObject(obj))
        return fail(rd, path, "expected an object, got %s", type_name(obj));
    for (c = obj->child; c != NULL; c = c->next) {
        int k, known = 0;
        for (k = 0; allowed[k] != NULL; k++)
            if (strcmp(allowed[k], c->string) == 0)
                known = 1;
        if (!known) {
            const char *hint = close_match(c->string, allowed);
            path_key(sub, path, c->string);
            if (hint != NULL)
                return fail(rd, sub, "unknown key (did you mean \"%s\"?)", hint);
            return fail(rd, sub, "unknown key");
        }
    }
    return 0;
}

/* obj[key] when present (*out NULL when absent and optional). */
static int get(reader *rd, const cJSON *obj, const char *path, const char *key, int required,
               const cJSON **out)
{
    *out = cJSON_GetObjectItemCaseSensitive(obj, key);
    if (*out == NULL && required) {
        char sub[PATH_MAX_LEN];
        path_key(sub, path, key);
        return fail(rd, sub, "missing (required)");
    }
    return 0;
}

static int get_number(reader *rd, const cJSON *it, const char *path, double *out)
{
    if (!cJSON_IsNumber(it))
        return fail(rd, path, "expected a number, got %s", type_name(it));
    if (!isfinite(it->valuedouble))
        return fail(rd, path, "not a finite number");
    *out = it->valuedouble;
    return 0;
}

/* An array of exactly n finite numbers. */
static int get_numbers(reader *rd, const cJSON *it, const char *path, int n, double *out)
{
    const cJSON *c;
    char sub[PATH_MAX_LEN];
    int i = 0;
    if (!cJSON_IsArray(it))
        return fail(rd, path, "expected an array of %d numbers, got %s", n, type_name(it));
    if (cJSON_GetArraySize(it) != n)
        return fail(rd, path, "expected %d numbers, got %d", n, cJSON_GetArraySize(it));
    for (c = it->child; c != NULL; c = c->next, i++) {
        path_index(sub, path, i);
        if (get_number(rd, c, sub, &out[i]) != 0)
            return -1;
    }
    return 0;
}

/* An integral number in [lo, hi]; capacity: 1 when hi is a build capacity. */
static int get_integer(reader *rd, const cJSON *it, const char *path, double lo, double hi,
                       const char *capacity, double *out)
{
    double v;
    char b[2][NUM_MAX];
    if (get_number(rd, it, path, &v) != 0)
        return -1;
    if (floor(v) < v || floor(v) > v)
        return fail(rd, path, "must be an integer");
    if (v < lo)
        return fail(rd, path, "must be >= %s", num(b[0], lo));
    if (v > hi) {
        if (capacity)
            return fail(rd, path, "%s exceeds this build's capacity %s = %s", num(b[0], v), capacity,
                        num(b[1], hi));
        return fail(rd, path, "must be <= %s", num(b[0], hi));
    }
    *out = v;
    return 0;
}

/* A finite number > 0 (strict) or >= 0. */
static int get_positive(reader *rd, const cJSON *obj, const char *path, const char *key, int strict,
                        double *out)
{
    const cJSON *it;
    char sub[PATH_MAX_LEN];
    path_key(sub, path, key);
    if (get(rd, obj, path, key, 1, &it) != 0 || get_number(rd, it, sub, out) != 0)
        return -1;
    if (strict ? !(*out > 0.0) : !(*out >= 0.0))
        return fail(rd, sub, strict ? "must be > 0" : "must be >= 0");
    return 0;
}

/* [xmin, ymin, xmax, ymax]; strict: xmin < xmax (the area), else <=. */
static int get_box(reader *rd, const cJSON *it, const char *path, int strict, double b[4])
{
    if (get_numbers(rd, it, path, 4, b) != 0)
        return -1;
    if (b[0] > b[2] || (strict && !(b[0] < b[2])))
        return fail(rd, path, strict ? "xmin >= xmax" : "xmin > xmax");
    if (b[1] > b[3] || (strict && !(b[1] < b[3])))
        return fail(rd, path, strict ? "ymin >= ymax" : "ymin > ymax");
    return 0;
}

static int get_limits(reader *rd, const cJSON *it, const char *path, phf_uav_limits *lim)
{
    static const char *const keys[] = {"speed_min", "speed_max", "turn_rate_max", NULL};
    double lo, hi, w;
    char sub[PATH_MAX_LEN], b[NUM_MAX];
    if (check_object(rd, it, path, keys) != 0 || get_positive(rd, it, path, "speed_min", 1, &lo) != 0
        || get_positive(rd, it, path, "speed_max", 1, &hi) != 0
        || get_positive(rd, it, path, "turn_rate_max", 1, &w) != 0)
        return -1;
    if (!(hi > lo)) {
        path_key(sub, path, "speed_max");
        return fail(rd, sub, "must be > speed_min (%s)", num(b, lo));
    }
    lim->speed_min = lo;
    lim->speed_max = hi;
    lim->turn_rate_max = w;
    return 0;
}

static int read_formation(reader *rd, const cJSON *fo, phf_formation *f)
{
    static const char *const keys[] = {"slots", "safety_radius", "speed", "uav", NULL};
    const char *path = "formation";
    const cJSON *slots, *uav, *c;
    char sub[PATH_MAX_LEN], sub2[PATH_MAX_LEN];
    double r, v, xy[2];
    int i, j, n;
    phf_status st;
    memset(f, 0, sizeof *f);
    if (check_object(rd, fo, path, keys) != 0 || get(rd, fo, path, "slots", 1, &slots) != 0
        || get_positive(rd, fo, path, "safety_radius", 0, &r) != 0
        || get_positive(rd, fo, path, "speed", 1, &v) != 0 || get(rd, fo, path, "uav", 1, &uav) != 0)
        return -1;
    if (!cJSON_IsArray(slots))
        return fail(rd, "formation.slots", "expected an array of [x, y], got %s", type_name(slots));
    n = cJSON_GetArraySize(slots);
    if (n < 1)
        return fail(rd, "formation.slots", "needs at least one slot");
    if (n > PHF_MAX_SLOTS)
        return fail(rd, "formation.slots", "%d slots exceed this build's capacity PHF_MAX_SLOTS = %d",
                    n, PHF_MAX_SLOTS);
    f->n_slots = n;
    f->speed = v;
    f->safety_radius = r;
    for (c = slots->child, i = 0; c != NULL; c = c->next, i++) {
        double d;
        char b[2][NUM_MAX];
        path_index(sub, "formation.slots", i);
        if (get_numbers(rd, c, sub, 2, xy) != 0)
            return -1;
        f->slot[i].x = xy[0];
        f->slot[i].y = xy[1];
        d = sqrt(xy[0] * xy[0] + xy[1] * xy[1]);
        if (d > r * (1.0 + 1e-12))
            return fail(rd, sub, "%s km from the centre, outside safety_radius %s km", num(b[0], d),
                        num(b[1], r));
        for (j = 0; j < i; j++)
            if (!(f->slot[j].x < xy[0] || f->slot[j].x > xy[0]) && !(f->slot[j].y < xy[1] || f->slot[j].y > xy[1]))
                return fail(rd, sub, "same position as formation.slots[%d]", j);
    }
    if (cJSON_IsArray(uav)) {
        if (cJSON_GetArraySize(uav) != n)
            return fail(rd, "formation.uav", "%d entries for %d slots", cJSON_GetArraySize(uav), n);
        for (c = uav->child, i = 0; c != NULL; c = c->next, i++) {
            path_index(sub2, "formation.uav", i);
            if (get_limits(rd, c, sub2, &f->uav[i]) != 0)
                return -1;
        }
    } else if (cJSON_IsObject(uav)) {
        if (get_limits(rd, uav, "formation.uav", &f->uav[0]) != 0)
            return -1;
        for (i = 1; i < n; i++)
            f->uav[i] = f->uav[0];
    } else {
        return fail(rd, "formation.uav", "expected an object or an array of objects, got %s",
                    type_name(uav));
    }
    st = phf_formation_validate(f);
    if (st != PHF_OK)
        return fail(rd, path, "rejected by the library: %s", phf_status_str(st));
    return 0;
}

static int read_pose(reader *rd, const cJSON *it, const char *path, const double area[4], phf_pose *p)
{
    double v[3];
    char b[6][NUM_MAX];
    if (get_numbers(rd, it, path, 3, v) != 0)
        return -1;
    if (v[0] < area[0] || v[0] > area[2] || v[1] < area[1] || v[1] > area[3])
        return fail(rd, path, "(%s, %s) lies outside the area [%s, %s] x [%s, %s]", num(b[0], v[0]),
                    num(b[1], v[1]), num(b[2], area[0]), num(b[3], area[2]), num(b[4], area[1]),
                    num(b[5], area[3]));
    p->x = v[0];
    p->y = v[1];
    p->heading = v[2];
    return 0;
}

/* An array of at most `capacity` entries (the build's capacity macro `name`). */
static int get_array(reader *rd, const cJSON *arr, const char *path, int capacity, const char *name, int *n)
{
    if (!cJSON_IsArray(arr))
        return fail(rd, path, "expected an array, got %s", type_name(arr));
    *n = cJSON_GetArraySize(arr);
    if (*n > capacity)
        return fail(rd, path, "%d entries exceed this build's capacity %s = %d", *n, name, capacity);
    return 0;
}

static int read_obstacles(reader *rd, const cJSON *arr, phf_threat_map *map)
{
    static const char *const keys[] = {"type", "box", NULL};
    const cJSON *c, *type, *box;
    char sub[PATH_MAX_LEN], sub2[PATH_MAX_LEN];
    double b[4];
    int i, n;
    if (get_array(rd, arr, "obstacles", PHF_MAX_OBSTACLES, "PHF_MAX_OBSTACLES", &n) != 0)
        return -1;
    for (c = arr->child, i = 0; c != NULL; c = c->next, i++) {
        path_index(sub, "obstacles", i);
        if (check_object(rd, c, sub, keys) != 0 || get(rd, c, sub, "type", 1, &type) != 0
            || get(rd, c, sub, "box", 1, &box) != 0)
            return -1;
        path_key(sub2, sub, "type");
        if (!cJSON_IsString(type))
            return fail(rd, sub2, "expected a string, got %s", type_name(type));
        if (strcmp(type->valuestring, "obstacle") == 0)
            map->rect[i].type = PHF_RECT_OBSTACLE;
        else if (strcmp(type->valuestring, "no_fly") == 0)
            map->rect[i].type = PHF_RECT_NO_FLY;
        else
            return fail(rd, sub2, "unknown type \"%s\" (expected \"obstacle\" or \"no_fly\")",
                        type->valuestring);
        path_key(sub2, sub, "box");
        if (get_box(rd, box, sub2, 0, b) != 0)
            return -1;
        map->rect[i].xmin = b[0];
        map->rect[i].ymin = b[1];
        map->rect[i].xmax = b[2];
        map->rect[i].ymax = b[3];
    }
    map->n_rects = n;
    return 0;
}

static int read_radars(reader *rd, const cJSON *arr, phf_threat_map *map)
{
    static const char *const keys[] = {"center", "radius", NULL};
    const cJSON *c, *center;
    char sub[PATH_MAX_LEN], sub2[PATH_MAX_LEN];
    double xy[2], r;
    int i, n;
    if (get_array(rd, arr, "radars", PHF_MAX_RADARS, "PHF_MAX_RADARS", &n) != 0)
        return -1;
    for (c = arr->child, i = 0; c != NULL; c = c->next, i++) {
        path_index(sub, "radars", i);
        path_key(sub2, sub, "center");
        if (check_object(rd, c, sub, keys) != 0 || get(rd, c, sub, "center", 1, &center) != 0
            || get_numbers(rd, center, sub2, 2, xy) != 0 || get_positive(rd, c, sub, "radius", 1, &r) != 0)
            return -1;
        map->radar[i].center.x = xy[0];
        map->radar[i].center.y = xy[1];
        map->radar[i].radius = r;
    }
    map->n_radars = n;
    return 0;
}

static int read_weights(reader *rd, const cJSON *w, phf_plan_settings *s)
{
    static const char *const keys[] = {"length", "bending", "radar", NULL};
    phf_real *dst[3];
    const cJSON *it;
    double v;
    int k;
    dst[0] = &s->w_length;
    dst[1] = &s->w_bending;
    dst[2] = &s->w_radar;
    if (check_object(rd, w, "planner.weights", keys) != 0)
        return -1;
    for (k = 0; k < 3; k++) {
        if (get(rd, w, "planner.weights", keys[k], 0, &it) != 0)
            return -1;
        if (it != NULL) {
            /* alpha > 0 (the fitness must stay finite), beta, gamma >= 0. */
            if (get_positive(rd, w, "planner.weights", keys[k], k == 0, &v) != 0)
                return -1;
            *dst[k] = v;
        }
    }
    return 0;
}

/* The integer keys of `planner`: name, range, capacity macro, destination. */
typedef struct int_key {
    const char *key;
    double lo, hi;
    const char *capacity;
} int_key;

static int read_planner(reader *rd, const cJSON *p, cli_scenario *out)
{
    static const char *const keys[] = {"seed", "populations", "particles", "generations",
                                       "migration_interval", "weights", "samples_per_segment",
                                       "optimizer", "continuity", NULL};
    static const int_key ints[] = {
        {"seed", 0.0, EXACT_INT_MAX, NULL},
        {"populations", 1.0, PHF_MAX_POPULATIONS, "PHF_MAX_POPULATIONS"},
        {"particles", 2.0, PHF_MAX_PARTICLES, "PHF_MAX_PARTICLES"},
        {"generations", 1.0, PHF_MAX_GENERATIONS, "PHF_MAX_GENERATIONS"},
        {"migration_interval", 0.0, PHF_MAX_GENERATIONS, NULL},
        /* The planner's range of N_p (phf_plan.c check_settings). */
        {"samples_per_segment", 2.0, 10000.0, NULL},
    };
    phf_plan_settings *s = &out->settings;
    const cJSON *it;
    char sub[PATH_MAX_LEN];
    double v = 0.0;
    size_t k;
    if (check_object(rd, p, "planner", keys) != 0)
        return -1;
    for (k = 0; k < sizeof ints / sizeof ints[0]; k++) {
        if (get(rd, p, "planner", ints[k].key, 0, &it) != 0)
            return -1;
        if (it == NULL)
            continue;
        path_key(sub, "planner", ints[k].key);
        if (get_integer(rd, it, sub, ints[k].lo, ints[k].hi, ints[k].capacity, &v) != 0)
            return -1;
        switch (k) {
        case 0: s->seed = (uint64_t)v; break;
        case 1: s->opt.populations = (int)v; break;
        case 2: s->opt.particles = (int)v; break;
        case 3: s->opt.generations = (int)v; break;
        case 4: s->opt.migration_interval = (int)v; break;
        default: s->samples_per_segment = (int)v; break;
        }
    }
    if (get(rd, p, "planner", "weights", 0, &it) != 0 || (it != NULL && read_weights(rd, it, s) != 0))
        return -1;
    if (get(rd, p, "planner", "optimizer", 0, &it) != 0)
        return -1;
    if (it != NULL) {
        if (!cJSON_IsString(it))
            return fail(rd, "planner.optimizer", "expected a string, got %s", type_name(it));
        if (strlen(it->valuestring) < 1 || strlen(it->valuestring) >= PHF_OPT_NAME_MAX)
            return fail(rd, "planner.optimizer", "name must have 1 to %d characters", PHF_OPT_NAME_MAX - 1);
        strcpy(out->optimizer, it->valuestring);
    }
    if (get(rd, p, "planner", "continuity", 0, &it) != 0)
        return -1;
    if (it != NULL) {
        if (!cJSON_IsString(it))
            return fail(rd, "planner.continuity", "expected a string, got %s", type_name(it));
        if (strcmp(it->valuestring, "G1") == 0)
            s->continuity = PHF_CONTINUITY_G1;
        else if (strcmp(it->valuestring, "G2") == 0)
            s->continuity = PHF_CONTINUITY_G2;
        else
            return fail(rd, "planner.continuity", "unknown value \"%s\" (expected \"G1\" or \"G2\")",
                        it->valuestring);
    }
    return 0;
}

static int read_document(reader *rd, const cJSON *doc, cli_scenario *out)
{
    static const char *const keys[] = {"format", "name", "area", "formation", "start", "goal",
                                       "obstacles", "radars", "planner", NULL};
    const cJSON *it;
    phf_threat_map *map = &out->sc.map;
    double area[4];
    int k;
    if (check_duplicates(rd, doc, "", 0) != 0)
        return -1;
    if (!cJSON_IsObject(doc))
        return fail(rd, "", "expected an object, got %s", type_name(doc));
    if (get(rd, doc, "", "format", 1, &it) != 0)
        return -1;
    if (!cJSON_IsString(it) || strcmp(it->valuestring, "phf-scenario/1") != 0)
        return fail(rd, "format", "expected the string \"phf-scenario/1\"");
    if (check_object(rd, doc, "", keys) != 0 || get(rd, doc, "", "name", 0, &it) != 0)
        return -1;
    if (it != NULL) {
        if (!cJSON_IsString(it))
            return fail(rd, "name", "expected a string, got %s", type_name(it));
        if (strlen(it->valuestring) >= CLI_NAME_MAX)
            return fail(rd, "name", "longer than %d bytes", CLI_NAME_MAX - 1);
        strcpy(out->name, it->valuestring);
    }
    if (get(rd, doc, "", "area", 1, &it) != 0 || get_box(rd, it, "area", 1, area) != 0)
        return -1;
    for (k = 0; k < 4; k++)
        map->area[k] = area[k];
    if (get(rd, doc, "", "formation", 1, &it) != 0 || read_formation(rd, it, &out->sc.formation) != 0)
        return -1;
    if (get(rd, doc, "", "start", 1, &it) != 0 || read_pose(rd, it, "start", area, &out->sc.start) != 0)
        return -1;
    if (get(rd, doc, "", "goal", 1, &it) != 0 || read_pose(rd, it, "goal", area, &out->sc.goal) != 0)
        return -1;
    if (get(rd, doc, "", "obstacles", 0, &it) != 0 || (it != NULL && read_obstacles(rd, it, map) != 0))
        return -1;
    if (get(rd, doc, "", "radars", 0, &it) != 0 || (it != NULL && read_radars(rd, it, map) != 0))
        return -1;
    if (get(rd, doc, "", "planner", 0, &it) != 0 || (it != NULL && read_planner(rd, it, out) != 0))
        return -1;
    return 0;
}

/* Line and column (1-based) of byte offset off. */
static int json_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/* The commonest slip, "[1, 2,]" or "{..., }": the parser stopped at (or,
 * for '}', just after) a closing bracket whose previous non-space character
 * is a comma.  1 with the bracket's offset.  The Python reader applies the
 * same rule (bindings/python/phf/_scenario.py), so both say the same. */
static int trailing_comma(const char *buf, size_t off, size_t *bracket)
{
    size_t i = off;
    while (i > 0 && (json_space(buf[i]) || buf[i] == '\0')) --i;
    if (buf[i] != '}' && buf[i] != ']') return 0;
    *bracket = i;
    while (i > 0 && json_space(buf[i - 1])) --i;
    return i > 0 && buf[i - 1] == ',';
}

static void line_col(const char *text, size_t off, int *line, int *col)
{
    size_t i;
    *line = 1;
    *col = 1;
    for (i = 0; i < off; i++) {
        if (text[i] == '\n') {
            (*line)++;
            *col = 1;
        } else {
            (*col)++;
        }
    }
}

/* cJSON reads numbers with strtod and so also takes "01", "1." and "-.5",
 * which are not JSON.  Offset of the first number token (outside strings)
 * that breaks the grammar -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?,
 * or len when there is none. */
static size_t bad_number(const char *t, size_t len)
{
    size_t i = 0;
    while (i < len) {
        if (t[i] == '"') {                     /* skip a string, escapes included */
            for (i++; i < len && t[i] != '"'; i++)
                if (t[i] == '\\')
                    i++;
            i++;
        } else if (t[i] == '-' || (t[i] >= '0' && t[i] <= '9')) {
            size_t start = i, d;
            if (t[i] == '-')
                i++;
            if (i < len && t[i] == '0')
                i++;
            else if (i < len && t[i] >= '1' && t[i] <= '9')
                while (i < len && t[i] >= '0' && t[i] <= '9')
                    i++;
            else
                return start;
            if (i < len && t[i] == '.') {
                for (d = ++i; i < len && t[i] >= '0' && t[i] <= '9'; i++)
                    ;
                if (i == d)
                    return start;
            }
            if (i < len && (t[i] == 'e' || t[i] == 'E')) {
                i++;
                if (i < len && (t[i] == '+' || t[i] == '-'))
                    i++;
                for (d = i; i < len && t[i] >= '0' && t[i] <= '9'; i++)
                    ;
                if (i == d)
                    return start;
            }
            if (i < len && (t[i] == '.' || t[i] == '-' || t[i] == '+' || t[i] == 'e' || t[i] == 'E'
                            || (t[i] >= '0' && t[i] <= '9')))
                return start;
        } else {
            i++;
        }
    }
    return len;
}

int cli_read_scenario(const char *text, size_t len, cli_scenario *out, char *err, size_t errcap)
{
    reader rd;
    cJSON *doc;
    char *buf;
    const char *end = NULL;
    size_t off;
    int rc, line, col;
    rd.err = err;
    rd.cap = errcap;
    memset(out, 0, sizeof *out);
    if (phf_plan_settings_default(&out->settings) != PHF_OK)
        return fail(&rd, "", "the library's default planner settings are unavailable");
    if (memchr(text, '\0', len) != NULL) {
        line_col(text, (size_t)((const char *)memchr(text, '\0', len) - text), &line, &col);
        snprintf(err, errcap, "malformed JSON: NUL byte at line %d, column %d", line, col);
        return -1;
    }
    /* cJSON wants the terminating NUL inside the length it is given. */
    buf = (char *)malloc(len + 1);
    if (buf == NULL) {
        snprintf(err, errcap, "out of memory");
        return -1;
    }
    memcpy(buf, text, len);
    buf[len] = '\0';
    doc = cJSON_ParseWithLengthOpts(buf, len + 1, &end, 1);
    if (doc == NULL) {
        const char *at = cJSON_GetErrorPtr();
        off = (at != NULL && at >= buf && at <= buf + len) ? (size_t)(at - buf) : len;
        size_t bracket;
        if (len > 0 && trailing_comma(buf, off < len ? off : len - 1, &bracket)) {
            line_col(buf, bracket, &line, &col);
            snprintf(err, errcap, "malformed JSON at line %d, column %d: a trailing comma before '%c'", line, col,
                     buf[bracket]);
            free(buf);
            return -1;
        }
        line_col(buf, off, &line, &col);
        if (off >= len)
            snprintf(err, errcap, "malformed JSON: unexpected end of input (truncated?) at line %d, column %d",
                     line, col);
        else
            snprintf(err, errcap, "malformed JSON at line %d, column %d", line, col);
        free(buf);
        return -1;
    }
    off = bad_number(buf, len);
    if (off < len) {
        line_col(buf, off, &line, &col);
        snprintf(err, errcap, "malformed JSON: invalid number at line %d, column %d", line, col);
        cJSON_Delete(doc);
        free(buf);
        return -1;
    }
    rc = read_document(&rd, doc, out);
    cJSON_Delete(doc);
    free(buf);
    return rc;
}
