// Linked into every libibis module so that a module whose sources are still being written
// (or a header-only one) remains a valid static library.
namespace ibis::detail {
int moduleAnchor() { return 0; }
}  // namespace ibis::detail
