#pragma once
// What a journal belongs to: the application's files (absolute paths and a
// hash of their content), the program and the controller. A journal is
// resumed only by the run it identifies; anything else would replay one
// program's steps against another's.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace indigologd::journal {

// {"files":[...],"files_hash":"...","program":"...","controller":"...",
// "loaded":[...],"loaded_hash":"..."}: `files` are those on the command
// line, `loaded` every other file of the application its loading brought
// in (a legacy main file's domain, say; indigologd.pl's
// application_sources/1). Throws std::runtime_error when a file cannot be read.
nlohmann::ordered_json application_identity(const std::vector<std::string>& files, const std::string& program,
                                            const std::string& controller,
                                            const std::vector<std::string>& loaded = {});

// Empty when `header` (a journal's header record) was written for
// `identity`; else what differs, for the error message.
std::string identity_mismatch(const nlohmann::ordered_json& header, const nlohmann::ordered_json& identity);

}  // namespace indigologd::journal
