/* metrics_output.c: the metrics as JSON (one frame, on stdout), as a readable
 * summary, and as CSV (every frame), and the per-frame tables the picture
 * scripts draw: the trace's segments with their wings, the wing rectangles,
 * and the box counts over a wide range of box sizes (the fitted ones marked). */
#include "ppcz_post.h"
#include "ppcz_error.h"

#include <errno.h>
#include <math.h>
#include <string.h>

/* JSON has no NaN: an undefined value (D of an empty trace) is null. */
static void json_number(FILE *out, const char *key, double value, const char *after)
{
    if (isfinite(value)) fprintf(out, "\"%s\": %.10g%s", key, value, after);
    else fprintf(out, "\"%s\": null%s", key, after);
}

void ppcz_post_metrics_write_json(FILE *out, const ppcz_post_fracture_metrics *m)
{
    fputc('{', out);
    json_number(out, "L1", m->L1, ", ");
    json_number(out, "L2", m->L2, ", ");
    json_number(out, "H1", m->H1, ", ");
    json_number(out, "H2", m->H2, ", ");
    json_number(out, "L", m->L, ", ");
    json_number(out, "SRS", m->SRS, ", ");
    json_number(out, "D", m->D, ", ");
    json_number(out, "D_R2", m->D_R2, ", ");
    json_number(out, "D_paper_grid", m->D_paper_grid, ", ");
    json_number(out, "D_paper_grid_R2", m->D_paper_grid_R2, ", ");
    fprintf(out, "\"n_fractured\": %ld}\n", m->n_fractured);
}

void ppcz_post_metrics_write_csv_header(FILE *out)
{
    fputs("frame [-],time [s],injection_time [s],step [-],increment [-],n_fractured [-],L1 [m],"
          "L2 [m],H1 [m],H2 [m],L [m],SRS [m^2],D [-],D_R2 [-],box_min [m],box_max [m],boxes [-],"
          "D_paper_grid [-],D_paper_grid_R2 [-],paper_grid_box_min [m],paper_grid_box_max [m],"
          "paper_grid_boxes [-]\n",
          out);
}

void ppcz_post_metrics_write_csv_row(FILE *out, const ppcz_post_frame_info *frame,
                                     double injection_start, const ppcz_post_fracture_metrics *m)
{
    const ppcz_post_box_counting *box = &m->box;
    fprintf(out, "%ld,%.10g,%.10g,%ld,%ld,%ld,", frame->number, frame->time,
            frame->time - injection_start, frame->step, frame->increment, m->n_fractured);
    fprintf(out, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,", m->L1, m->L2, m->H1, m->H2,
            m->L, m->SRS, m->D, m->D_R2);
    fprintf(out, "%.10g,%.10g,%d,", box->count ? box->box_size[box->count - 1] : NAN,
            box->count ? box->box_size[0] : NAN, box->count);
    const ppcz_post_box_counting *paper = &m->paper_grid_box;
    fprintf(out, "%.10g,%.10g,%.10g,%.10g,%d\n", m->D_paper_grid, m->D_paper_grid_R2,
            paper->count ? paper->box_size[paper->count - 1] : NAN,
            paper->count ? paper->box_size[0] : NAN, paper->count);
}

/* "wellbore (x, y) m, radius r m, from the results file", the radius only when known. */
static void write_wellbore(FILE *out, const ppcz_post_wellbore *wellbore)
{
    fprintf(out, "wellbore (%g, %g) m, ", wellbore->centre[0], wellbore->centre[1]);
    if (isfinite(wellbore->radius)) fprintf(out, "radius %g m, ", wellbore->radius);
    fprintf(out, "from the %s", wellbore->source);
}

void ppcz_post_metrics_write_summary(FILE *out, const ppcz_post_result *result,
                                     const ppcz_post_frame_info *frame,
                                     const ppcz_post_options *options,
                                     const ppcz_post_fracture_metrics *m)
{
    fprintf(out, "%s (run %s), frame %ld (time %g s): %ld fractured cohesive elements "
            "(share of strength lost >= %g)\n", result->path,
            result->run_status[0] ? result->run_status : "status not recorded", frame->number,
            frame->time, m->n_fractured, options->damage_threshold);
    if (options->wellbore_network)
        fprintf(out, "%ld fractured elements not connected to the wellbore left out\n", m->n_dropped);
    write_wellbore(out, &m->wellbore);
    fprintf(out, "; fracture direction (%.4f, %.4f)\n", m->direction[0], m->direction[1]);
    for (int w = 0; w < 2; w++)
        fprintf(out, "wing %d: L%d = %.6g m, H%d = %.6g m (%ld segments)\n", w + 1, w + 1,
                m->wing[w].length, w + 1, m->wing[w].width, m->wing[w].segment_count);
    fprintf(out, "L = %.6g m, SRS = %.6g m^2\n", m->L, m->SRS);
    if (m->box.count) {
        fprintf(out, "D = %.4f (R^2 = %.4f) over boxes %.4g..%.4g m (%d sizes) of %s grid\n", m->D,
                m->D_R2, m->box.box_size[m->box.count - 1], m->box.box_size[0], m->box.count,
                options->specimen_grid ? "the specimen's" : "the trace's own");
        const ppcz_post_box_counting *paper = &m->paper_grid_box;
        if (paper->count)
            fprintf(out, "D = %.4f (R^2 = %.4f) by the paper's grid over the specimen (eqs. 21-22), "
                    "boxes %.4g..%.4g m (%d sizes)\n", m->D_paper_grid, m->D_paper_grid_R2,
                    paper->box_size[paper->count - 1], paper->box_size[0], paper->count);
    } else {
        fprintf(out, "D undefined: no fractured trace of positive extent\n");
    }
}

static int open_table(const char *path, FILE **out)
{
    *out = fopen(path, "w");
    PPCZ_CHECK(*out, PPCZ_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    return 0;
}

static int close_table(const char *path, FILE *out)
{
    int failed = ferror(out);
    failed |= fclose(out) != 0;
    PPCZ_CHECK(!failed, PPCZ_ERR_IO, "%s: write failed", path);
    return 0;
}

int ppcz_post_segments_write_csv(const char *path, const ppcz_post_fracture_set *set,
                                 const ppcz_post_mesh *mesh)
{
    FILE *out;
    PPCZ_CALL(open_table(path, &out));
    fputs("x0 [m],y0 [m],x1 [m],y1 [m],wing [-],element [-],opening [m],elset [-]\n", out);
    for (long s = 0; s < set->count; s++) {
        const ppcz_post_segment *g = &set->segments[s];
        long e = set->element[s];
        int elset = mesh->cohesive_elset ? mesh->cohesive_elset[e] : -1;
        fprintf(out, "%.10g,%.10g,%.10g,%.10g,%d,%ld,%.6g,%s\n", g->a[0], g->a[1], g->b[0], g->b[1],
                set->wing[s], mesh->cohesive_ids[e], set->opening[s],
                elset >= 0 ? mesh->elset_names[elset] : "");
    }
    return close_table(path, out);
}

int ppcz_post_wings_write_csv(const char *path, const ppcz_post_fracture_metrics *m)
{
    FILE *out;
    PPCZ_CALL(open_table(path, &out));
    fputs("wing [-],segments [-],length [m],width [m],direction_x [-],direction_y [-],"
          "wellbore_x [m],wellbore_y [m],along_min [m],along_max [m],across_min [m],"
          "across_max [m],wellbore_radius [m]\n", out);
    for (int w = 0; w < 2; w++) {
        const ppcz_post_wing_extent *x = &m->wing[w];
        fprintf(out, "%d,%ld,%.10g,%.10g,%.10g,%.10g,", w + 1, x->segment_count, x->length,
                x->width, x->direction[0], x->direction[1]);
        fprintf(out, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", m->wellbore.centre[0],
                m->wellbore.centre[1], x->along[0], x->along[1], x->across[0], x->across[1],
                m->wellbore.radius);
    }
    return close_table(path, out);
}

/* The scan of box_counts.csv: from twice the trace's extent down to `smallest`
 * in steps of 2^(1/4), on the fit's grid. */
static int write_box_scan(FILE *out, const ppcz_post_segment *segments, long count,
                          const ppcz_post_box_counting *box, double smallest)
{
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (long s = 0; s < count; s++)
        for (int d = 0; d < 2; d++) {
            lo[d] = fmin(lo[d], fmin(segments[s].a[d], segments[s].b[d]));
            hi[d] = fmax(hi[d], fmax(segments[s].a[d], segments[s].b[d]));
        }
    double extent = fmax(hi[0] - lo[0], hi[1] - lo[1]);
    for (double size = 2 * extent; size >= smallest; size /= pow(2, 0.25)) {
        long boxes;
        PPCZ_CALL(ppcz_post_box_count_anchored(segments, count, size,
                                               box->anchored ? box->anchor : NULL, &boxes));
        fprintf(out, "%.10g,%ld,0\n", size, boxes);
    }
    return 0;
}

/* The fitted sizes, then a scan from twice the trace's extent down to a
 * quarter of the smallest fitted box, so that the picture can show how D
 * depends on the range. */
int ppcz_post_box_counts_write_csv(const char *path, const ppcz_post_segment *segments, long count,
                                   const ppcz_post_fracture_metrics *m)
{
    int status = 0, closed;
    FILE *out = NULL;
    const ppcz_post_box_counting *box = &m->box;
    PPCZ_CALL(open_table(path, &out));
    fputs("box_size [m],box_count [-],in_fit [-]\n", out);
    for (int k = 0; k < box->count; k++)
        fprintf(out, "%.10g,%ld,1\n", box->box_size[k], box->box_count[k]);
    if (count > 0 && box->count > 0) {
        double smallest = box->box_size[box->count - 1] / 4;
        PPCZ_CALL_GOTO(write_box_scan(out, segments, count, box, smallest));
    }
done:
    closed = close_table(path, out);
    return status < 0 ? status : closed;
}
