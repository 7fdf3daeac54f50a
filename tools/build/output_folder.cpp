// write_output_folder (build/output_folder.h): lock, stage, commit, and on any failure or
// fatal signal put everything back. Helpers for signals, the lock and leftovers are in
// build/output_guard.cpp.
#include "build/output_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <map>
#include <set>
#include <system_error>
#include <thread>

#include "build/output_guard.h"
#include "common/source_file.h"

namespace sk {
namespace fs = std::filesystem;
using output_detail::SignalDeferral;
using output_detail::make_dirs;
using output_detail::Place;
using output_detail::place_of;
using output_detail::stop_point;

namespace {

std::string reason(int e) { return std::generic_category().message(e); }

// Absolute, lexically normal, no trailing separator.
fs::path normal_absolute(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  if (a.filename().empty() && a != a.root_path()) a = a.parent_path();
  return a;
}

struct Entry {
  std::size_t file = 0;  // in the list: the bytes (the last of a path given twice)
  fs::path rel;          // below the output folder
  fs::path dest;         // where it goes (the folder's own symlinks resolved)
  fs::path stage;        // where it is staged
  bool beside = false;   // staged as a temporary file in the destination's folder
  bool staged = false;
  enum class Done { No, Exchanged, MovedAside, Created } done = Done::No;
  std::string aside() const { return stage.string() + ".old"; }
};

class Transaction {
 public:
  Transaction(const fs::path& out_dir, const OutputFiles& files)
      : files_(files), shown_(display_path(out_dir)), out_(normal_absolute(out_dir)) {}
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  bool prepare(std::string* err);
  bool stage(int threads, std::string* err);
  bool commit(std::string* err);

 private:
  static bool fail(std::string* err, std::string msg) {
    *err = std::move(msg);
    return false;
  }
  std::string shown(const Entry& e) const { return display_path(files_[e.file].first); }
  bool interrupted(std::string* err) const {
    return fail(err, fmt::format("{}: interrupted ({}): nothing was written", shown_,
                                 output_detail::signal_name(SignalDeferral::fatal_pending())));
  }
  bool lock(std::string* err);
  void make_staging_root();
  bool plan(std::string* err);
  int replace(Entry& e);
  std::string roll_back();

  const OutputFiles& files_;
  std::string shown_;  // the folder as given
  fs::path out_, real_;
  bool existed_ = false, committed_ = false;
  int lock_fd_ = -1, stage_fd_ = -1, root_errno_ = 0;
  fs::path stage_root_;
  Place stage_place_;
  std::vector<Entry> entries_;
  std::vector<fs::path> made_dirs_;  // made in the output folder, outermost first
};

Transaction::~Transaction() {
  for (const Entry& e : entries_)
    if (e.beside && e.staged) ::unlink(e.stage.c_str()), ::unlink(e.aside().c_str());
  std::error_code ec;
  if (!stage_root_.empty()) fs::remove_all(stage_root_, ec);
  if (!committed_)
    for (auto it = made_dirs_.rbegin(); it != made_dirs_.rend(); ++it) ::rmdir(it->c_str());
  if (stage_fd_ >= 0) ::close(stage_fd_);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // the lock goes with it
}

bool Transaction::lock(std::string* err) {
  lock_fd_ = ::open(real_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0) return fail(err, fmt::format("{}: cannot open the folder: {}", shown_, reason(errno)));
  double waited = 0;
  int r = output_detail::lock_folder(lock_fd_, &waited);
  if (r == EINTR) return interrupted(err);
  if (r != 0)
    return fail(err, fmt::format("{}: busy: another shadekit build has been writing this folder for {:.1f} s "
                                 "(SHADEKIT_LOCK_TIMEOUT sets how long to wait): nothing was written",
                                 shown_, waited));
  return true;
}

bool Transaction::prepare(std::string* err) {
  struct stat st {};
  if (::stat(out_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) return fail(err, fmt::format("{}: not a folder: nothing was written", shown_));
    existed_ = true;
    std::error_code ec;
    real_ = fs::canonical(out_, ec);
    if (ec) real_ = out_;
    if (!lock(err)) return false;
  } else if (errno == ENOENT) {
    if (::lstat(out_.c_str(), &st) == 0)
      return fail(err, fmt::format("{}: a symbolic link to nothing: nothing was written", shown_));
    std::error_code ec;
    fs::create_directories(out_.parent_path(), ec);
    if (ec) return fail(err, fmt::format("{}: cannot create the folder: {}", shown_, ec.message()));
    fs::path parent = fs::canonical(out_.parent_path(), ec);
    real_ = (ec ? out_.parent_path() : parent) / out_.filename();
  } else {
    return fail(err, fmt::format("{}: cannot open the folder: {}", shown_, reason(errno)));
  }
  make_staging_root();
  if (!existed_ && stage_root_.empty())
    return fail(err, fmt::format("{}: cannot create the folder: {}", shown_, reason(root_errno_)));
  return plan(err);
}

// "<parent>/.<name>.shadekit-staging-XXXXXX", flock()ed from before it has that name (so a
// lockable one is always a leftover), on the parent's file system. None when the parent
// cannot have it (not writable, another file system than an existing output folder).
void Transaction::make_staging_root() {
  const fs::path parent = real_.parent_path();
  const std::string name = real_.filename().string();
  Place pp, op;
  if (name.empty() || !place_of(parent, &pp)) return void(root_errno_ = name.empty() ? EINVAL : errno);
  if (existed_ && (!place_of(real_, &op) || op != pp)) return void(root_errno_ = EXDEV);
  output_detail::remove_stale_staging(parent, name);
  for (int attempt = 0; attempt < 8; ++attempt) {
    std::string tmpl = (parent / ("." + name + ".shadekit-new-XXXXXX")).string();
    if (!::mkdtemp(tmpl.data())) return void(root_errno_ = errno);
    int fd = ::open(tmpl.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) ::flock(fd, LOCK_EX | LOCK_NB);  // none on this file system: nobody else locks either
    fs::path root = parent / (output_detail::staging_prefix(name) + tmpl.substr(tmpl.size() - 6));
    if (fd >= 0 && ::renameat2(AT_FDCWD, tmpl.c_str(), AT_FDCWD, root.c_str(), RENAME_NOREPLACE) == 0) {
      stage_fd_ = fd;
      stage_root_ = root;
      stage_place_ = pp;
      return;
    }
    root_errno_ = errno;
    if (fd >= 0) ::close(fd);
    ::rmdir(tmpl.c_str());
  }
}

bool Transaction::plan(std::string* err) {
  std::map<fs::path, std::size_t> index;  // rel -> entry
  for (std::size_t i = 0; i < files_.size(); ++i) {
    fs::path rel = normal_absolute(files_[i].first).lexically_relative(out_);
    if (rel.empty() || rel == "." || *rel.begin() == "..")
      return fail(err, fmt::format("internal error: {} is not in the output folder {}: nothing was written",
                                   display_path(files_[i].first), shown_));
    auto [it, fresh] = index.emplace(rel, entries_.size());
    if (!fresh) {
      entries_[it->second].file = i;
      continue;
    }
    Entry e;
    e.file = i;
    e.rel = rel;
    e.dest = real_ / rel;
    entries_.push_back(std::move(e));
  }
  std::map<fs::path, Place> places;  // destination folder -> the mount it is (or will be) on
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    Entry& e = entries_[k];
    const fs::path dir = e.dest.parent_path();
    if (existed_) {
      struct stat st {};
      if (::lstat(e.dest.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        return fail(err, fmt::format("{}: a folder is in the way of the file: nothing was written", shown(e)));
      auto d = places.find(dir);
      if (d == places.end()) {
        fs::path up = dir;  // the nearest folder that exists
        while (::stat(up.c_str(), &st) != 0 && errno == ENOENT && up != real_) up = up.parent_path();
        Place where;
        if (::stat(up.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || !place_of(up, &where))
          return fail(err, fmt::format("{}: cannot create its folder: {} is not a folder: nothing was written",
                                       shown(e), display_path(up)));
        d = places.emplace(dir, where).first;
      }
      e.beside = stage_root_.empty() || d->second != stage_place_;
    }
    e.stage = e.beside ? dir / fmt::format(".shadekit-tmp-{}-{}", static_cast<long>(::getpid()), k)
                       : stage_root_ / e.rel;
  }
  return true;
}

bool Transaction::stage(int threads, std::string* err) {
  if (SignalDeferral::fatal_pending()) return interrupted(err);
  // Folders first, on this thread: in the staging folder, or (beside) the output folder's own.
  std::vector<std::vector<std::size_t>> groups;  // entries per folder, as first met
  std::map<fs::path, std::size_t> group_of;
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const Entry& e = entries_[k];
    const fs::path dir = e.stage.parent_path();
    auto [it, fresh] = group_of.emplace(dir, groups.size());
    if (fresh) {
      groups.emplace_back();
      int en = 0;
      std::error_code ec;
      if (!e.beside) fs::create_directories(dir, ec), en = ec.value();
      else make_dirs(dir, &made_dirs_, &en);
      if (en) return fail(err, fmt::format("{}: cannot create its folder: {}", shown(e), reason(en)));
    }
    groups[it->second].push_back(k);
  }
  // The files, a folder per thread at a time (creating a file takes its folder's lock).
  std::vector<int> errors(entries_.size(), 0);
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t g; (g = next++) < groups.size();)
      for (std::size_t k : groups[g]) {
        if (stop || SignalDeferral::fatal_pending()) {
          stop = true;
          return;
        }
        stop_point("stage", k);
        Entry& e = entries_[k];
        errors[k] = write_new_file(e.stage, files_[e.file].second);
        if (errors[k] == EEXIST && e.beside && ::unlink(e.stage.c_str()) == 0)  // a killed build's
          errors[k] = write_new_file(e.stage, files_[e.file].second);
        e.staged = errors[k] == 0;
        if (errors[k]) {
          stop = true;
          return;
        }
      }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < groups.size(); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (SignalDeferral::fatal_pending()) return interrupted(err);
  for (std::size_t k = 0; k < entries_.size(); ++k)
    if (errors[k])
      return fail(err, fmt::format("{}: cannot write the file: {}", shown(entries_[k]), reason(errors[k])));
  return true;
}

// Puts e.stage at e.dest; the file it replaces ends up at e.stage (or e.aside()). 0 or errno.
int Transaction::replace(Entry& e) {
  const char* from = e.stage.c_str();
  const char* to = e.dest.c_str();
  for (int attempt = 0; attempt < 2; ++attempt) {
    struct stat st {};
    if (::lstat(to, &st) == 0) {
      if (S_ISDIR(st.st_mode)) return EISDIR;
      if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_EXCHANGE) == 0) {
        e.done = Entry::Done::Exchanged;
        if (::lstat(from, &st) == 0 && S_ISDIR(st.st_mode)) {  // a folder was put there meanwhile
          ::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_EXCHANGE);
          e.done = Entry::Done::No;
          return EISDIR;
        }
        return 0;
      }
      if (errno != EINVAL && errno != ENOSYS) return errno;
      // No RENAME_EXCHANGE on this file system: the old file aside, then the new one in.
      if (::rename(to, e.aside().c_str()) != 0) return errno;
      if (::rename(from, to) != 0) {
        int en = errno;
        ::rename(e.aside().c_str(), to);
        return en;
      }
      e.done = Entry::Done::MovedAside;
      return 0;
    }
    if (errno != ENOENT) return errno;
    if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) == 0) return e.done = Entry::Done::Created, 0;
    if (errno == EEXIST) continue;  // made meanwhile: swap with it
    if (errno != EINVAL && errno != ENOSYS) return errno;
    if (::rename(from, to) == 0) return e.done = Entry::Done::Created, 0;
    return errno;
  }
  return EEXIST;
}

// Undoes the files committed so far, last first. Empty, or what could not be put back.
std::string Transaction::roll_back() {
  std::string failed;
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    Entry& e = *it;
    int r = 0;
    switch (e.done) {
      case Entry::Done::No: continue;
      case Entry::Done::Exchanged:
        r = ::renameat2(AT_FDCWD, e.stage.c_str(), AT_FDCWD, e.dest.c_str(), RENAME_EXCHANGE);
        break;
      case Entry::Done::MovedAside: r = ::rename(e.aside().c_str(), e.dest.c_str()); break;
      case Entry::Done::Created: r = ::rename(e.dest.c_str(), e.stage.c_str()); break;
    }
    if (r != 0 && failed.empty())
      failed = fmt::format("putting the old {} back failed too: {}", shown(e), reason(errno));
    e.done = Entry::Done::No;
  }
  for (auto it = made_dirs_.rbegin(); it != made_dirs_.rend(); ++it) ::rmdir(it->c_str());
  made_dirs_.clear();
  return failed;
}

bool Transaction::commit(std::string* err) {
  const bool new_folder = !existed_;
  if (new_folder) {  // a new folder: the staging folder, renamed into place
    ::fchmod(stage_fd_, 0777 & ~output_detail::current_umask());  // mkdtemp made it 0700
    stop_point("commit", 0);
    int r = ::renameat2(AT_FDCWD, stage_root_.c_str(), AT_FDCWD, real_.c_str(), RENAME_NOREPLACE);
    int en = r == 0 ? 0 : errno;
    if (en == EINVAL || en == ENOSYS) {  // no RENAME_NOREPLACE here
      struct stat st {};
      en = ::lstat(real_.c_str(), &st) == 0 ? EEXIST : ::rename(stage_root_.c_str(), real_.c_str()) == 0 ? 0 : errno;
    }
    if (en == 0) {
      stage_root_.clear();
      committed_ = true;
      return true;
    }
    if (en != EEXIST && en != ENOTEMPTY)
      return fail(err, fmt::format("{}: cannot create the folder: {}", shown_, reason(en)));
    // Another build made it meanwhile: into it file by file, as into any existing folder.
    struct stat st {};
    if (::stat(real_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      return fail(err, fmt::format("{}: not a folder: nothing was written", shown_));
    existed_ = true;
    if (!lock(err)) return false;
  }
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    Entry& e = entries_[k];
    if (!new_folder) stop_point("commit", k);  // (a new folder's one stop was before its rename)
    int en = 0;
    if (!e.beside) make_dirs(e.dest.parent_path(), &made_dirs_, &en);
    if (!en) en = output_detail::fail_point("commit", k) ? EIO : replace(e);
    if (en) {
      std::string why = fmt::format("{}: cannot replace the file: {}", shown(e), reason(en));
      std::string back = roll_back();
      return fail(err, back.empty() ? why + " (the files before it were put back)" : why + "; " + back);
    }
  }
  committed_ = true;
  return true;
}

}  // namespace

bool write_output_folder(const fs::path& out_dir, const OutputFiles& files, int threads, std::string* err) {
  if (files.empty()) return true;
  SignalDeferral signals;  // destroyed last: a signal held is delivered once all is cleaned up
  Transaction tx(out_dir, files);
  return tx.prepare(err) && tx.stage(threads, err) && tx.commit(err);
}

}  // namespace sk
