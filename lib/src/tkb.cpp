// placeholder: the .tkb reader/writer is being written (issue 2, part 2).
#include "throwkit/tkb.hpp"
