/* t07-field-cutout: the field specimen (decks/field.ini, Table 2) cut to
 * 0.5 m at a 12.5 mm mesh, 0.2 s of injection, through ppcz-prep, ppcz-run and
 * ppcz-post.  At 90/93 MPa with 65 MPa pore pressure the fracture must leave
 * the wellbore as two wings along sigma_H (the x axis) and reach most of the
 * way to the specimen's edge, with the volume balance closed.  This guards the
 * modelling that makes it so: sigma_h read apart from sigma_H, the drilling
 * step, and the well fluid pushing the wall (without any of them the rock
 * spalls along the wall and L stays at the hole's size, 0.20 m).  It runs the
 * nodal element scheme, a quarter of the default's increments here; the
 * default gives the same two wings (L 0.425 against 0.429 m,
 * docs/field-specimen.md, "The KGD-verified element scheme"). */
#include "program_runs.h"
#include "test_report.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

int main(int argc, char **argv)
{
    (void)argc;
    setvbuf(stdout, NULL, _IOLBF, 0);
    char build[512], data[600], command[4096], out[8192];
    snprintf(build, sizeof build, "%s", argv[0]);
    char *tests = strstr(build, "tests/post/");
    if (!tests) { puts("run me as BUILD/tests/post/t07-field-cutout"); return 1; }
    *tests = '\0';
    snprintf(data, sizeof data, "%stests/post/t07-data", build);
    snprintf(command, sizeof command, "rm -rf %s && mkdir -p %s", data, data);
    CHECK(run_capture(command, NULL, 0) == 0);

    snprintf(command, sizeof command,
             "%sbin/ppcz-prep decks/field.ini -o %s/cutout.inp --quiet --set domain.width_m=0.5 "
             "--set domain.height_m=0.5 --set mesh.size_m=0.0125 --set mesh.wellbore_size_m=0.0125 "
             "--set mesh.gravel_size_m=0.0125 --set packing.classes_mm=40-50,20-30,10-20 "
             "--set injection.duration_s=0.2 --set cohesive.integration=nodal "
             "--set cohesive.conductance=point", build, data);
    CHECK_MSG(run_capture(command, NULL, 0) == 0, "ppcz-prep the field cut-out");
    snprintf(command, sizeof command, "%sbin/ppcz-run %s/cutout.inp -o %s/cutout.h5 2>&1", build,
             data, data);
    int solved = run_capture_end(command, out, sizeof out); /* the summary is last */
    const char *balance = strstr(out, "relative error ");
    double balance_error = balance ? strtod(balance + strlen("relative error "), NULL) : NAN;
    CHECK_MSG(solved == 0, "ppcz-run converges to the end of injection");
    const char *newton = strstr(out, "newton iterations");
    if (newton)
        printf("%.*s\n", (int)strcspn(newton, "\n"), newton);
    test_error_bound("field cut-out: mass balance (relative)", balance_error, 1e-9);

    snprintf(command, sizeof command, "%sbin/ppcz-post %s/cutout.h5 --last --json -o %s", build,
             data, data);
    CHECK(run_capture(command, out, sizeof out) == 0);
    printf("ppcz-post --json: %s", out);
    double length = json_number(out, "L", NULL);
    snprintf(command, sizeof command, "grep -o 'fracture direction ([^)]*)' %s/summary.txt", data);
    double dx = NAN, dy = NAN;
    CHECK(run_capture(command, out, sizeof out) == 0 &&
          sscanf(out, "fracture direction (%lf, %lf)", &dx, &dy) == 2);
    double angle = atan2(fabs(dy), fabs(dx)) * 180 / M_PI;
    printf("fracture direction (%g, %g): %.1f degrees from sigma_H; L = %g m\n", dx, dy, angle,
           length);
    test_error_bound("field cut-out: fracture direction from sigma_H (degrees)", angle, 10.0);
    CHECK_MSG(length >= 0.4, "the wings reach at least 80 % of the 0.5 m specimen");
    return test_summary();
}
