#include "model.h"
int scn_model_check_obj(const char *path, struct scn_error *err)
{
    (void)path, (void)err;
    return 0;
}
