// The viewer's files, compiled into the library (cmake/EmbedViewerAssets.cmake) so that writing
// viewer.html needs nothing at run time: the page's layout, its script, and three.js as the
// viewer/ package pins it (npm). Internal to the output writers.
#pragma once

#include <string>

namespace manipopt::viewer_assets {

std::string PageTemplate();  ///< viewer/viewer.html, with the places the writer fills
std::string PageScript();    ///< viewer/viewer.js, an ES module that imports "three"
std::string ThreeModule();   ///< three.module.min.js from viewer/node_modules

}  // namespace manipopt::viewer_assets
