// Compiled against one layer's include paths only (tests/CMakeLists.txt, layer_include_check):
// HEADER names a header of a higher layer, which must not be found, or one of a lower layer,
// which must be (the control that shows the check fails for the right reason).
#include HEADER
