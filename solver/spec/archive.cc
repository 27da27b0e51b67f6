// KeyPath: a key path found by visiting the fields.
#include <manipopt/solver/spec/archive.h>

namespace manipopt {
namespace {

// The key path of one member, by its address.
class KeyFinder final : public KeyPathArchive {
 public:
  explicit KeyFinder(const void* member) : member_(member) {}
  std::string key;

  void Visit(const Field& f, bool* v) override { Match(f, v); }
  void Visit(const Field& f, double* v) override { Match(f, v); }
  void Visit(const Field& f, long* v) override { Match(f, v); }
  void Visit(const Field& f, std::string* v) override { Match(f, v); }
  void Visit(const Field& f, std::optional<double>* v) override { Match(f, v); }
  void Visit(const Field& f, Eigen::VectorXd* v) override { Match(f, v); }
  void Visit(const Field& f, std::vector<std::string>* v) override { Match(f, v); }

 protected:
  void Member(const Field& f, const void* member) override { Match(f, member); }

 private:
  void Match(const Field& f, const void* member) {
    if (member == member_ && key.empty()) key = PathOf(f);
  }

  const void* member_;
};

}  // namespace

std::string KeyPath(const std::function<void(Archive*)>& serialize, const void* member) {
  KeyFinder finder(member);
  serialize(&finder);
  return finder.key;
}

}  // namespace manipopt
