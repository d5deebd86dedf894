/* t08-abaqus-error-path: the element built with -DPPCZ_ABAQUS reports a
 * fatal input error through STDB_ABQERR (error-and-stop level, the message
 * naming element and property) and then calls XIT, never returning to the
 * analysis with a half-made result. */
#include <stdio.h>
#include <string.h>
#include <sys/wait.h>

#include "test_report.h"

int main(int argc, char **argv)
{
    (void)argc;
    char command[4096], output[4096] = "";
    const char *slash = strrchr(argv[0], '/');
    snprintf(command, sizeof command, "%.*s/abaqus-error-host", slash ? (int)(slash - argv[0]) : 1,
             slash ? argv[0] : ".");
    FILE *pipe = popen(command, "r");
    CHECK_MSG(pipe != NULL, "the Abaqus-style host runs");
    if (!pipe)
        return test_summary();
    size_t n = fread(output, 1, sizeof output - 1, pipe);
    output[n] = '\0';
    int status = pclose(pipe);
    printf("%s", output);
    CHECK_MSG(strstr(output, "STDB_ABQERR LOP= -3") != NULL, "message at the error-and-stop level");
    CHECK_MSG(strstr(output, "PPCZ element 99") && strstr(output, "PROPS(5)"),
              "message names the element and the property");
    CHECK_MSG(strstr(output, "XIT called") != NULL, "XIT ends the analysis");
    CHECK_MSG(strstr(output, "returned from UEL") == NULL, "UEL does not return after XIT");
    CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 3, "the host stopped through XIT");
    return test_summary();
}
