/// \file
/// \brief The toolkit's version.
#pragma once

namespace ilc {

/// \brief The toolkit's version. \return the CMake project version
const char* toolkit_version();

}  // namespace ilc
