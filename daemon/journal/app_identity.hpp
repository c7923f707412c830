#pragma once
// What a journal belongs to: the application's files (absolute paths and a
// hash of their content), the program and the controller. A journal is
// resumed only by the run it identifies; anything else would replay one
// program's steps against another's.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace indigologd::journal {

// {"files":[...],"files_hash":"...","program":"...","controller":"..."}.
// Throws std::runtime_error when a file cannot be read.
nlohmann::ordered_json application_identity(const std::vector<std::string>& files, const std::string& program,
                                            const std::string& controller);

// Empty when `header` (a journal's header record) was written for
// `identity`; else what differs, for the error message.
std::string identity_mismatch(const nlohmann::ordered_json& header, const nlohmann::ordered_json& identity);

}  // namespace indigologd::journal
