#pragma once
#include <SWI-Prolog.h>

namespace indigologd::prolog {

// A foreign frame around one query: term references created inside it are
// released at the end; by default its bindings are undone too (discard), or
// kept with keep() when the query's results must outlive the frame.
class Frame {
public:
    Frame() : fid_(PL_open_foreign_frame()) {}
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;
    ~Frame() {
        if (keep_) PL_close_foreign_frame(fid_);
        else PL_discard_foreign_frame(fid_);
    }
    void keep() { keep_ = true; }
    // Undo everything since the frame opened; the frame stays open.
    void rewind() { PL_rewind_foreign_frame(fid_); }

private:
    fid_t fid_;
    bool keep_ = false;
};

}  // namespace indigologd::prolog
