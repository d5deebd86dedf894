/* scene.c: the scene file (INI, read with libinih) and its --set overrides.
 *
 * One table lists every key: section, name, kind, where it lands in struct
 * ppcz_prep_scene and the factor that converts the documented unit to SI.  The
 * reader, the overrides and docs/scene.md all follow that table, so a key
 * cannot be accepted in one place and unknown in another. */
#include "ppcz_prep.h"
#include "ppcz_error.h"
#include "ppcz_path.h"

#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum key_kind { K_DOUBLE, K_INT, K_SEED, K_STRING, K_ENUM, K_CLASSES, K_BOX, K_INCLUSIONS };

struct scene_key {
    const char *section, *name;
    enum key_kind kind;
    size_t offset;
    double scale;           /* documented unit -> SI */
    double min, max;        /* accepted range, in the documented unit */
    const char *choices;    /* K_ENUM: names separated by '|', value = position */
};

#define F(member) offsetof(struct ppcz_prep_scene, member)
#define MPA 1e6
#define GPA 1e9
#define DEG (PPCZ_PI / 180.0)
#define BIG 1e300

static const struct scene_key keys[] = {
    {"scene", "name", K_STRING, F(name), 1, 0, 0, NULL},
    {"domain", "width_m", K_DOUBLE, F(width), 1, 1e-6, 1e6, NULL},
    {"domain", "height_m", K_DOUBLE, F(height), 1, 1e-6, 1e6, NULL},
    {"domain", "thickness_m", K_DOUBLE, F(thickness), 1, 1e-9, 1e6, NULL},
    {"wellbore", "diameter_m", K_DOUBLE, F(wellbore_diameter), 1, 0, 1e6, NULL},
    {"wellbore", "x_m", K_DOUBLE, F(wellbore_x), 1, -1e6, 1e6, NULL},
    {"wellbore", "y_m", K_DOUBLE, F(wellbore_y), 1, -1e6, 1e6, NULL},
    {"mesh", "method", K_ENUM, F(mesh_method), 1, 0, 0, "structured|conforming"},
    {"mesh", "size_m", K_DOUBLE, F(mesh_size), 1, 1e-9, 1e6, NULL},
    {"mesh", "wellbore", K_ENUM, F(wellbore_mesh), 1, 0, 0, "staircase|round"},
    {"mesh", "wellbore_size_m", K_DOUBLE, F(wellbore_mesh_size), 1, 0, 1e6, NULL},
    {"mesh", "gravel_size_m", K_DOUBLE, F(gravel_mesh_size), 1, 0, 1e6, NULL},
    {"mesh", "min_quality", K_DOUBLE, F(min_quality), 1, 0, 1, NULL},
    {"mesh", "core_width_m", K_DOUBLE, F(core_width), 1, 0, 1e6, NULL},
    {"mesh", "core_height_m", K_DOUBLE, F(core_height), 1, 0, 1e6, NULL},
    {"mesh", "growth_ratio", K_DOUBLE, F(growth_ratio), 1, 1, 2, NULL},
    {"mesh", "renumber", K_ENUM, F(renumber), 1, 0, 0, "none|metis"},
    {"mesh", "recombine", K_ENUM, F(recombine), 1, 0, 0, "no|yes"},
    {"packing", "grading", K_ENUM, F(grading), 1, 0, 0, "fuller_walraven|uniform"},
    {"packing", "classes_mm", K_CLASSES, F(class_count), 1e-3, 1e-6, 1e9, NULL},
    {"packing", "fraction", K_DOUBLE, F(fraction), 1, 0, 0.95, NULL},
    {"packing", "count", K_INT, F(count), 1, 0, 10000000, NULL},
    {"packing", "seed", K_SEED, F(seed), 1, 0, 0, NULL},
    {"packing", "min_gap_mm", K_DOUBLE, F(min_gap), 1e-3, 0, 1e9, NULL},
    {"packing", "inclusions_mm", K_INCLUSIONS, F(inclusion_count), 1e-3, 0, 0, NULL},
#define MATERIAL_KEYS(sec, m)                                                              \
    {sec, "young_modulus_gpa", K_DOUBLE, F(m.young_modulus), GPA, 1e-9, 1e6, NULL},        \
    {sec, "poisson_ratio", K_DOUBLE, F(m.poisson_ratio), 1, -0.999, 0.4999, NULL},         \
    {sec, "permeability_um2", K_DOUBLE, F(m.permeability), 1e-12, 0, 1e9, NULL},           \
    {sec, "porosity", K_DOUBLE, F(m.porosity), 1, 0, 0.99, NULL},                          \
    {sec, "tensile_strength_mpa", K_DOUBLE, F(m.tensile_strength), MPA, 1e-12, 1e6, NULL}, \
    {sec, "shear_strength_mpa", K_DOUBLE, F(m.shear_strength), MPA, 1e-12, 1e6, NULL},     \
    {sec, "mode_I_energy_j_m2", K_DOUBLE, F(m.mode_I_energy), 1, 1e-12, 1e12, NULL},      \
    {sec, "mode_II_energy_j_m2", K_DOUBLE, F(m.mode_II_energy), 1, 1e-12, 1e12, NULL}
    MATERIAL_KEYS("matrix", matrix),
    MATERIAL_KEYS("gravel", gravel),
    {"interface", "tensile_strength_mpa", K_DOUBLE, F(interface.tensile_strength), MPA, 1e-12, 1e6, NULL},
    {"interface", "shear_strength_mpa", K_DOUBLE, F(interface.shear_strength), MPA, 1e-12, 1e6, NULL},
    {"interface", "mode_I_energy_j_m2", K_DOUBLE, F(interface.mode_I_energy), 1, 1e-12, 1e12, NULL},
    {"interface", "mode_II_energy_j_m2", K_DOUBLE, F(interface.mode_II_energy), 1, 1e-12, 1e12, NULL},
    {"stress", "sigma_H_mpa", K_DOUBLE, F(sigma_H), MPA, -1e6, 1e6, NULL},
    {"stress", "sigma_h_mpa", K_DOUBLE, F(sigma_h), MPA, -1e6, 1e6, NULL},
    {"stress", "sigma_H_azimuth_deg", K_DOUBLE, F(sigma_H_azimuth), DEG, -360, 360, NULL},
    {"stress", "pore_pressure_mpa", K_DOUBLE, F(pore_pressure), MPA, -1e6, 1e6, NULL},
    {"fluid", "viscosity_mpa_s", K_DOUBLE, F(viscosity), 1e-3, 1e-12, 1e12, NULL},
    {"fluid", "power_law_index", K_DOUBLE, F(power_law_index), 1, 0.01, 10, NULL},
    {"fluid", "leakoff_m_per_pa_s", K_DOUBLE, F(leakoff), 1, 0, 1, NULL},
    {"fluid", "pore_fluid_viscosity_mpa_s", K_DOUBLE, F(pore_fluid_viscosity), 1e-3, 1e-12, 1e12, NULL},
    {"fluid", "pore_fluid_density_kg_m3", K_DOUBLE, F(pore_fluid_density), 1, 1e-6, 1e6, NULL},
    {"fluid", "gravity_m_s2", K_DOUBLE, F(gravity), 1, 1e-6, 1e6, NULL},
    {"fluid", "fluid_bulk_modulus_gpa", K_DOUBLE, F(fluid_bulk_modulus), GPA, 0, 1e6, NULL},
    {"fluid", "grain_bulk_modulus_gpa", K_DOUBLE, F(grain_bulk_modulus), GPA, 0, 1e6, NULL},
    {"cohesive", "insertion", K_ENUM, F(insertion), 1, 0, 0, "global|region|line|none"},
    {"cohesive", "region_m", K_BOX, F(region), 1, 0, 0, NULL},
    {"cohesive", "line_m", K_BOX, F(line), 1, 0, 0, NULL},
    {"cohesive", "element_form", K_INT, F(element_form), 1, 10, 14, NULL},
    {"cohesive", "penalty_rule", K_ENUM, F(penalty_rule), 1, 0, 0, "modulus|fixed"},
    {"cohesive", "penalty_factor", K_DOUBLE, F(penalty_factor), 1, 1e-6, 1e9, NULL},
    {"cohesive", "penalty_stiffness_pa_m", K_DOUBLE, F(penalty_stiffness), 1, 1e-6, 1e30, NULL},
    {"cohesive", "shear_penalty_ratio", K_DOUBLE, F(shear_penalty_ratio), 1, 1e-6, 1e6, NULL},
    {"cohesive", "bk_eta", K_DOUBLE, F(bk_eta), 1, 0.1, 20, NULL},
    {"cohesive", "initial_gap_m", K_DOUBLE, F(initial_gap), 1, 0, 1, NULL},
    {"cohesive", "viscous_regularization_s", K_DOUBLE, F(viscous_regularization), 1, 0, 1e9, NULL},
    {"cohesive", "max_damage", K_DOUBLE, F(max_damage), 1, 0.5, 1, NULL},
    {"cohesive", "residual_traction", K_DOUBLE, F(residual_traction), 1, 1e-12, 0.1, NULL},
    {"cohesive", "integration", K_ENUM, F(integration), 1, 0, 0, "gauss|nodal"},
    {"cohesive", "conductance", K_ENUM, F(conductance), 1, 0, 0, "element|point"},
    {"injection", "location", K_ENUM, F(injection_location), 1, 0, 0, "wellbore|point"},
    {"injection", "mode", K_ENUM, F(injection_mode), 1, 0, 0, "rate|pressure"},
    {"injection", "rate_m3_s", K_DOUBLE, F(injection_rate), 1, 0, 1e6, NULL},
    {"injection", "pressure_mpa", K_DOUBLE, F(injection_pressure), MPA, -1e6, 1e6, NULL},
    {"injection", "duration_s", K_DOUBLE, F(injection_duration), 1, 1e-12, 1e12, NULL},
    {"injection", "x_m", K_DOUBLE, F(injection_x), 1, -1e6, 1e6, NULL},
    {"injection", "y_m", K_DOUBLE, F(injection_y), 1, -1e6, 1e6, NULL},
    {"injection", "connection_half_angle_deg", K_DOUBLE, F(connection_half_angle), DEG, 0, 90, NULL},
    {"time", "initial_increment_s", K_DOUBLE, F(dt_initial), 1, 1e-15, 1e12, NULL},
    {"time", "min_increment_s", K_DOUBLE, F(dt_min), 1, 1e-15, 1e12, NULL},
    {"time", "max_increment_s", K_DOUBLE, F(dt_max), 1, 1e-15, 1e12, NULL},
    {"time", "utol_mpa", K_DOUBLE, F(utol), MPA, 1e-12, 1e9, NULL},
    {"time", "output_frequency", K_INT, F(output_frequency), 1, 1, 1000000, NULL},
    {"time", "output_stress", K_INT, F(output_stress), 1, 0, 1, NULL},
    {"time", "max_increments", K_INT, F(max_increments), 1, 1, 100000000, NULL},
    {"boundary", "drained", K_INT, F(drained_boundary), 1, 0, 1, NULL},
    {"boundary", "fracture_outlet", K_INT, F(fracture_outlet), 1, 0, 1, NULL},
    {"boundary", "mechanical", K_ENUM, F(mechanical_boundary), 1, 0, 0, "rollers|traction"},
};
#define KEY_COUNT ((int)(sizeof keys / sizeof keys[0]))

/* Where each key was last set: line number in the scene, -1 for --set, 0 default. */
static _Thread_local int key_line[KEY_COUNT];
static _Thread_local char key_file[512];

void ppcz_prep_scene_defaults(struct ppcz_prep_scene *s)
{
    memset(s, 0, sizeof *s);
    memset(key_line, 0, sizeof key_line);
    snprintf(s->name, sizeof s->name, "specimen");
    s->width = s->height = 0.3;
    s->thickness = 1.0;
    s->mesh_method = PPCZ_MESH_STRUCTURED;
    s->mesh_size = 0.005;
    s->min_quality = 0.05;
    s->growth_ratio = 1;
    s->renumber = 1;
    s->grading = PPCZ_GRADING_FULLER_WALRAVEN;
    s->seed = 1;
    s->min_gap = 0.001;
    s->matrix = (struct ppcz_prep_material){36.7e9, 0.248, 0.57e-15, 0.1, 8.1e6, 81e6, 40, 1800};
    s->gravel = (struct ppcz_prep_material){50.1e9, 0.247, 0.12e-15, 0.05, 12.4e6, 124e6, 100, 4500};
    s->interface = (struct ppcz_prep_interface){7.4e6, 74e6, 20, 900};
    s->viscosity = 0.12;
    s->power_law_index = 1;
    s->leakoff = 1e-14;
    s->pore_fluid_viscosity = 1e-3;
    s->pore_fluid_density = 1000;
    s->gravity = 9.8;
    s->fluid_bulk_modulus = 2.2e9;
    s->insertion = PPCZ_INSERT_GLOBAL;
    s->element_form = 14;
    s->penalty_rule = PPCZ_PENALTY_MODULUS;
    s->penalty_factor = 50;
    s->shear_penalty_ratio = 1;
    s->bk_eta = 2.284;
    s->initial_gap = 1e-6;
    s->viscous_regularization = 0;
    s->max_damage = 0; /* from residual_traction */
    s->residual_traction = 1e-3;
    s->injection_rate = 1e-6;
    s->injection_duration = 1;
    s->connection_half_angle = PPCZ_PI / 2;
    s->dt_initial = 1e-3;
    s->dt_min = 1e-9;
    s->dt_max = 0.05;
    s->utol = 10e6;
    s->output_frequency = 10;
    s->output_stress = 1;
    s->max_increments = 100000;
    s->drained_boundary = 1;
}

/* Sections match in any case; key names exactly, because sigma_H_mpa and
 * sigma_h_mpa differ only in case (a wrongly cased key is reported unknown). */
static int find_key(const char *section, const char *name)
{
    for (int i = 0; i < KEY_COUNT; i++)
        if (strcasecmp(keys[i].section, section) == 0 && strcmp(keys[i].name, name) == 0)
            return i;
    return -1;
}

static int known_section(const char *section)
{
    for (int i = 0; i < KEY_COUNT; i++)
        if (strcasecmp(keys[i].section, section) == 0)
            return 1;
    return 0;
}

/* Parse one number, whole token, finite. */
static int parse_double(const char *text, double *value)
{
    char *end;
    while (*text == ' ' || *text == '\t')
        text++;
    if (!*text)
        return 0;
    *value = strtod(text, &end);
    while (*end == ' ' || *end == '\t')
        end++;
    return *end == '\0' && isfinite(*value);
}

/* Parse up to max numbers separated by commas, spaces, semicolons or dashes
 * used as range separators ("10-20"); returns how many were read, -1 on junk. */
static int parse_list(const char *text, double *values, int max, const char *separators)
{
    char buffer[1024];
    if (strlen(text) >= sizeof buffer)
        return -1;
    strcpy(buffer, text);
    int n = 0;
    char *save = NULL;
    for (char *tok = strtok_r(buffer, separators, &save); tok; tok = strtok_r(NULL, separators, &save)) {
        if (n >= max || !parse_double(tok, &values[n]))
            return -1;
        n++;
    }
    return n;
}

/* A value refused: the reason goes into why (the caller adds where). */
static int refuse(char *why, size_t why_size, const char *format, ...)
    __attribute__((format(printf, 3, 4)));
static int refuse(char *why, size_t why_size, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(why, why_size, format, args);
    va_end(args);
    return PPCZ_ERR_INPUT;
}

static int apply_double(const struct scene_key *key, char *base, const char *value, char *why,
                        size_t why_size)
{
    double v;
    if (!parse_double(value, &v))
        return refuse(why, why_size, "'%s.%s' needs a number, got '%s'", key->section, key->name,
                      value);
    if (v < key->min || v > key->max)
        return refuse(why, why_size, "'%s.%s' = %g is outside [%g, %g]", key->section, key->name,
                      v, key->min, key->max);
    *(double *)base = v * key->scale;
    return 0;
}

static int apply_int(const struct scene_key *key, char *base, const char *value, char *why,
                     size_t why_size)
{
    double v;
    int element_form = strcmp(key->name, "element_form") == 0;
    if (!parse_double(value, &v) || v != floor(v) || v < key->min || v > key->max ||
        (element_form && v != 10 && v != 14))
        return refuse(why, why_size, "'%s.%s' needs an integer in [%g, %g]%s, got '%s'",
                      key->section, key->name, key->min, key->max,
                      element_form ? " (10 or 14)" : "", value);
    *(int *)base = (int)v;
    return 0;
}

static int apply_seed(const struct scene_key *key, char *base, const char *value, char *why,
                      size_t why_size)
{
    char *end;
    unsigned long long seed = strtoull(value, &end, 10);
    if (end == value || *end || value[0] == '-')
        return refuse(why, why_size, "'%s.%s' needs a non-negative integer, got '%s'", key->section,
                      key->name, value);
    *(uint64_t *)base = seed;
    return 0;
}

/* One of the key's '|'-separated names, any case; stores its position. */
static int apply_enum(const struct scene_key *key, char *base, const char *value, char *why,
                      size_t why_size)
{
    const char *c = key->choices;
    for (int index = 0; *c; index++) {
        size_t len = strcspn(c, "|");
        if (strlen(value) == len && strncasecmp(value, c, len) == 0) {
            *(int *)base = index;
            return 0;
        }
        c += len + (c[len] == '|');
    }
    return refuse(why, why_size, "'%s.%s' must be one of %s, got '%s'", key->section, key->name,
                  key->choices, value);
}

static int apply_box(const struct scene_key *key, char *base, const char *value, char *why,
                     size_t why_size)
{
    double list[4];
    if (parse_list(value, list, 4, ", \t") != 4)
        return refuse(why, why_size, "'%s.%s' needs 4 numbers x0, y0, x1, y1, got '%s'",
                      key->section, key->name, value);
    memcpy(base, list, sizeof list);
    return 0;
}

static int apply_classes(const struct scene_key *key, struct ppcz_prep_scene *s, const char *value,
                         char *why, size_t why_size)
{
    double list[2 * PPCZ_MAX_CLASSES];
    int n = parse_list(value, list, 2 * PPCZ_MAX_CLASSES, ",- \t");
    if (n <= 0 || n % 2)
        return refuse(why, why_size, "'%s.%s' needs diameter ranges 'min-max, min-max, ...' (at most "
                      "%d), got '%s'", key->section, key->name, PPCZ_MAX_CLASSES, value);
    for (int c = 0; c < n / 2; c++)
        if (!(list[2 * c] > 0 && list[2 * c + 1] >= list[2 * c]))
            return refuse(why, why_size, "'%s.%s': class %d needs 0 < min <= max, got %g-%g",
                          key->section, key->name, c + 1, list[2 * c], list[2 * c + 1]);
    s->class_count = n / 2;
    for (int c = 0; c < n / 2; c++) {
        s->class_min[c] = list[2 * c] * key->scale;
        s->class_max[c] = list[2 * c + 1] * key->scale;
    }
    return 0;
}

static int apply_inclusions(const struct scene_key *key, struct ppcz_prep_scene *s,
                            const char *value, char *why, size_t why_size)
{
    double list[3 * PPCZ_MAX_INCLUSIONS + 1];
    int n = strlen(value) == 0 ? 0 : parse_list(value, list, 3 * PPCZ_MAX_INCLUSIONS, ",; \t");
    if (n < 0 || n % 3)
        return refuse(why, why_size, "'%s.%s' needs 'x y diameter; ...' triples (at most %d), got '%s'",
                      key->section, key->name, PPCZ_MAX_INCLUSIONS, value);
    s->inclusion_count = n / 3;
    for (int i = 0; i < n / 3; i++) {
        for (int j = 0; j < 3; j++)
            s->inclusion[i][j] = list[3 * i + j] * key->scale;
        if (!(s->inclusion[i][2] > 0))
            return refuse(why, why_size, "'%s.%s': inclusion %d needs a positive diameter",
                          key->section, key->name, i + 1);
    }
    return 0;
}

/* Apply value to key k: 0, or PPCZ_ERR_INPUT with the reason in why. */
static int apply_key(struct ppcz_prep_scene *s, int k, const char *value, char *why, size_t why_size)
{
    const struct scene_key *key = &keys[k];
    char *base = (char *)s + key->offset;
    switch (key->kind) {
    case K_DOUBLE:
        return apply_double(key, base, value, why, why_size);
    case K_INT:
        return apply_int(key, base, value, why, why_size);
    case K_SEED:
        return apply_seed(key, base, value, why, why_size);
    case K_STRING:
        snprintf(s->name, sizeof s->name, "%s", value);
        return 0;
    case K_ENUM:
        return apply_enum(key, base, value, why, why_size);
    case K_BOX:
        return apply_box(key, base, value, why, why_size);
    case K_CLASSES:
        return apply_classes(key, s, value, why, why_size);
    case K_INCLUSIONS:
        return apply_inclusions(key, s, value, why, why_size);
    }
    return refuse(why, why_size, "'%s.%s': unknown kind of key", key->section, key->name);
}

/* libinih gives no line number to the handler; a reader that counts lines does. */
struct reader_state {
    FILE *file;
    int line;
    struct ppcz_prep_scene *scene;
    int error_line;
    char message[512];
};

static char *counting_reader(char *str, int num, void *stream)
{
    struct reader_state *state = stream;
    char *got = fgets(str, num, state->file);
    if (got)
        state->line++;
    return got;
}

static int scene_handler(void *user, const char *section, const char *name, const char *value)
{
    struct reader_state *state = user;
    char why[400];
    if (state->error_line)
        return 1; /* keep the first error only */
    int k = find_key(section, name);
    if (k < 0) {
        if (!known_section(section))
            snprintf(state->message, sizeof state->message, "unknown section '[%s]' (key '%s')", section, name);
        else
            snprintf(state->message, sizeof state->message, "unknown key '%s.%s'", section, name);
        state->error_line = state->line;
        return 0;
    }
    if (apply_key(state->scene, k, value, why, sizeof why) < 0) {
        snprintf(state->message, sizeof state->message, "%s", why);
        state->error_line = state->line;
        return 0;
    }
    key_line[k] = state->line;
    return 1;
}

int ppcz_prep_scene_read(struct ppcz_prep_scene *scene, const char *path)
{
    struct reader_state state = {.scene = scene};
    PPCZ_CALL(ppcz_path_check_input(path, "scene"));
    state.file = fopen(path, "r");
    if (!state.file)
        return PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot open the scene file", path);
    snprintf(scene->path, sizeof scene->path, "%s", path);
    snprintf(key_file, sizeof key_file, "%s", path);
    int rc = ini_parse_stream(counting_reader, &state, scene_handler, &state);
    fclose(state.file);
    /* inih reads on past a line it cannot parse (a '[domain' without ']'),
     * so the first error may be its, before one of ours it caused */
    if (state.error_line && !(rc > 0 && rc < state.error_line))
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: %s", path, state.error_line, state.message);
    if (rc > 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "%s:%d: not a 'key = value' line or a [section]", path, rc);
    if (rc < 0)
        return PPCZ_FAIL(PPCZ_ERR_IO, "%s: cannot read the scene file", path);
    return 0;
}

int ppcz_prep_scene_set(struct ppcz_prep_scene *scene, const char *assignment)
{
    char section[64], name[128], why[400];
    const char *dot = strchr(assignment, '.'), *eq = strchr(assignment, '=');
    if (!dot || !eq || dot > eq || (size_t)(dot - assignment) >= sizeof section ||
        (size_t)(eq - dot - 1) >= sizeof name)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "--set '%s': expected section.key=value", assignment);
    memcpy(section, assignment, (size_t)(dot - assignment));
    section[dot - assignment] = '\0';
    memcpy(name, dot + 1, (size_t)(eq - dot - 1));
    name[eq - dot - 1] = '\0';
    int k = find_key(section, name);
    if (k < 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "--set '%s': unknown %s '%s%s%s'", assignment,
                         known_section(section) ? "key" : "section", section,
                         known_section(section) ? "." : "", known_section(section) ? name : "");
    if (apply_key(scene, k, eq + 1, why, sizeof why) < 0)
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "--set: %s", why);
    key_line[k] = -1;
    return 0;
}

const char *ppcz_prep_scene_origin(const struct ppcz_prep_scene *scene, const char *section, const char *key)
{
    static _Thread_local char origin[600];
    (void)scene;
    int k = find_key(section, key);
    if (k < 0 || key_line[k] == 0)
        snprintf(origin, sizeof origin, "default %s.%s", section, key);
    else if (key_line[k] < 0)
        snprintf(origin, sizeof origin, "--set %s.%s", section, key);
    else
        snprintf(origin, sizeof origin, "%s:%d: %s.%s", key_file, key_line[k], section, key);
    return origin;
}

int ppcz_prep_scene_validate(const struct ppcz_prep_scene *s)
{
    double r = 0.5 * s->wellbore_diameter;
    PPCZ_CHECK(fabs(s->wellbore_x) + r < 0.5 * s->width && fabs(s->wellbore_y) + r < 0.5 * s->height,
               PPCZ_ERR_INPUT, "%s: the wellbore does not fit inside the domain",
               ppcz_prep_scene_origin(s, "wellbore", "diameter_m"));
    PPCZ_CHECK(s->mesh_size < 0.5 * fmin(s->width, s->height), PPCZ_ERR_INPUT,
               "%s: mesh size %g m leaves fewer than 2 elements across the domain",
               ppcz_prep_scene_origin(s, "mesh", "size_m"), s->mesh_size);
    PPCZ_CHECK(s->fraction == 0 || s->count == 0, PPCZ_ERR_INPUT,
               "%s: give either packing.fraction or packing.count, not both",
               ppcz_prep_scene_origin(s, "packing", "count"));
    PPCZ_CHECK((s->fraction == 0 && s->count == 0) || s->class_count > 0, PPCZ_ERR_INPUT,
               "%s: gravel requested but no size classes (packing.classes_mm)",
               ppcz_prep_scene_origin(s, "packing", "fraction"));
    PPCZ_CHECK(s->dt_min <= s->dt_initial && s->dt_initial <= s->dt_max, PPCZ_ERR_INPUT,
               "%s: need min_increment_s <= initial_increment_s <= max_increment_s",
               ppcz_prep_scene_origin(s, "time", "initial_increment_s"));
    PPCZ_CHECK(!(s->insertion == PPCZ_INSERT_LINE &&
                 s->line[0] == s->line[2] && s->line[1] == s->line[3]),
               PPCZ_ERR_INPUT, "%s: line insertion needs a line of non-zero length",
               ppcz_prep_scene_origin(s, "cohesive", "line_m"));
    PPCZ_CHECK(!(s->insertion == PPCZ_INSERT_REGION &&
                 (s->region[2] <= s->region[0] || s->region[3] <= s->region[1])),
               PPCZ_ERR_INPUT, "%s: region insertion needs x0 < x1 and y0 < y1",
               ppcz_prep_scene_origin(s, "cohesive", "region_m"));
    PPCZ_CHECK(!(s->injection_location == PPCZ_INJECT_WELLBORE && s->wellbore_diameter == 0 &&
                 s->insertion != PPCZ_INSERT_NONE),
               PPCZ_ERR_INPUT, "%s: injection at the wellbore, but the scene has no wellbore "
               "(set injection.location = point)", ppcz_prep_scene_origin(s, "injection", "location"));
    /* a pressure-controlled injection holds every fracture-fluid node at the
     * injection pressure, which would override the outlet's p0 */
    PPCZ_CHECK(!(s->fracture_outlet && s->injection_mode == PPCZ_INJECT_PRESSURE),
               PPCZ_ERR_INPUT, "%s: a fracture outlet needs injection.mode = rate (the pressure "
               "mode holds all the fracture fluid at the injection pressure)",
               ppcz_prep_scene_origin(s, "boundary", "fracture_outlet"));
    /* the faces' pressure load carries the normal stress only: the in-situ
     * stress must have no shear on them */
    PPCZ_CHECK(!(s->mechanical_boundary == PPCZ_BOUNDARY_TRACTION &&
                 fabs(0.5 * (s->sigma_H - s->sigma_h) * sin(2 * s->sigma_H_azimuth)) >
                     1e-9 * fmax(fabs(s->sigma_H), fabs(s->sigma_h))),
               PPCZ_ERR_INPUT, "%s: traction on the faces needs sigma_H along x or y "
               "(stress.sigma_H_azimuth_deg 0 or 90, here %g): the faces' pressure load has no shear",
               ppcz_prep_scene_origin(s, "boundary", "mechanical"), s->sigma_H_azimuth / DEG);
    /* measured (scripts/stress, docs/reliability.md): from 50 to 10^4 E/h the
     * demo's peak pressure moves by 1.6 %; below, the intact elements' own
     * compliance, h/(f E) each, softens the rock (-4.6 % at 10) */
    if (s->penalty_rule == PPCZ_PENALTY_MODULUS && s->penalty_factor < 20)
        fprintf(stderr,
                "ppcz-prep: warning: %s: penalty_factor %g is below 20: the intact "
                "cohesive elements then soften the rock by about 1/%g of an element's "
                "compliance each (on the demo, factor 10 lowers the peak pressure by 4.6 %%; "
                "docs/reliability.md)\n",
                ppcz_prep_scene_origin(s, "cohesive", "penalty_factor"), s->penalty_factor,
                s->penalty_factor);
    for (int i = 0; i < s->inclusion_count; i++) {
        const double *a = s->inclusion[i];
        PPCZ_CHECK(fabs(a[0]) + a[2] / 2 <= s->width / 2 && fabs(a[1]) + a[2] / 2 <= s->height / 2,
                   PPCZ_ERR_INPUT, "%s: inclusion %d at (%g, %g) m leaves the domain",
                   ppcz_prep_scene_origin(s, "packing", "inclusions_mm"), i + 1, a[0], a[1]);
        if (r > 0)
            PPCZ_CHECK(hypot(a[0] - s->wellbore_x, a[1] - s->wellbore_y) >= r + a[2] / 2,
                       PPCZ_ERR_INPUT, "%s: inclusion %d overlaps the wellbore",
                       ppcz_prep_scene_origin(s, "packing", "inclusions_mm"), i + 1);
        for (int j = 0; j < i; j++) {
            const double *b = s->inclusion[j];
            PPCZ_CHECK(hypot(a[0] - b[0], a[1] - b[1]) >= 0.5 * (a[2] + b[2]) + s->min_gap,
                       PPCZ_ERR_INPUT, "%s: inclusions %d and %d overlap (closer than min_gap_mm)",
                       ppcz_prep_scene_origin(s, "packing", "inclusions_mm"), j + 1, i + 1);
        }
    }
    return 0;
}

/* For docs and tests: the number of keys the scene knows. */
int ppcz_prep_scene_key_count(void) { return KEY_COUNT; }
