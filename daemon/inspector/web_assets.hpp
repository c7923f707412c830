#pragma once
// The inspector's page (daemon/inspector/web/), embedded in the executable
// at build time (embed_web.cmake), so that the page always matches the API
// of the daemon serving it and an installed daemon needs no data folder.
#include <string_view>

namespace indigologd::inspector {

struct WebAsset {
    std::string_view path;          // "/index.html", "/inspector.js", ...
    std::string_view content_type;
    std::string_view body;
};

// nullptr when there is no such file. "/" is "/index.html".
const WebAsset* find_web_asset(std::string_view path);

}  // namespace indigologd::inspector
