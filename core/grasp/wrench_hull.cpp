#include "core/grasp/wrench_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

namespace gaze {

namespace {

/// Qhull's messages go to an in-memory stream so that they reach the caller, not stderr.
class MessageStream {
public:
   MessageStream() : file_(open_memstream(&buffer_, &size_)) {}
   ~MessageStream() {
      if (file_) std::fclose(file_);
      std::free(buffer_);
   }
   MessageStream(const MessageStream &) = delete;
   MessageStream &operator=(const MessageStream &) = delete;

   FILE *file() const noexcept { return file_; }

   /// The first non-empty line written so far.
   std::string first_line() {
      if (!file_) return {};
      std::fflush(file_);
      if (!buffer_) return {};
      std::string text(buffer_, size_);
      const size_t start = text.find_first_not_of(" \n\r\t");
      if (start == std::string::npos) return {};
      return text.substr(start, text.find('\n', start) - start);
   }

private:
   char *buffer_ = nullptr;
   size_t size_ = 0;
   FILE *file_;
};

/// Frees everything Qhull allocated for one hull, whether it succeeded or not.
struct QhullSession {
   qhT qh;
   explicit QhullSession(FILE *errors) { qh_zero(&qh, errors); }
   ~QhullSession() {
      qh_freeqhull(&qh, !qh_ALL);
      int still_long = 0, still_total = 0;
      qh_memfreeshort(&qh, &still_long, &still_total);
   }
   QhullSession(const QhullSession &) = delete;
   QhullSession &operator=(const QhullSession &) = delete;
};

} // namespace

namespace {

/// One Qhull run with `options`; fills `result` (built or error).
void run_qhull(const std::vector<double> &points, int dimension, const char *options, HullOriginMargin &result) {
   MessageStream messages;
   if (!messages.file()) {
      result.error = "cannot open a message stream for Qhull";
      return;
   }
   // Qhull keeps a pointer to the coordinates and, with ismalloc false, never writes or frees them;
   // its signature is not const-correct, nor is it for the command.
   std::vector<coordT> coordinates(points.begin(), points.end());
   std::string command = options;
   const int count = static_cast<int>(points.size() / static_cast<size_t>(dimension));

   QhullSession session(messages.file());
   qhT *qh = &session.qh;
   result.qhull_code = qh_new_qhull(qh, dimension, count, coordinates.data(), False, command.data(), nullptr, messages.file());
   if (result.qhull_code != qh_ERRnone) {
      result.error = messages.first_line();
      if (result.error.empty()) result.error = "Qhull failed with exit code " + std::to_string(result.qhull_code);
      return;
   }
   result.margin = std::numeric_limits<double>::infinity();
   result.facet_count = 0;
   facetT *facet;
   FORALLfacets {
      ++result.facet_count;
      const double margin = -facet->offset;
      if (margin < result.margin) {
         result.margin = margin;
         result.nearest_normal.assign(facet->normal, facet->normal + dimension);
      }
   }
   if (result.facet_count == 0 || !std::isfinite(result.margin)) {
      result.error = "Qhull returned no usable facet";
      return;
   }
   result.error.clear();
   result.built = true;
}

} // namespace

HullOriginMargin hull_origin_margin(const std::vector<double> &points, int dimension) {
   HullOriginMargin result;
   if (dimension < 2 || points.size() % static_cast<size_t>(dimension) != 0) {
      result.error = "point array of " + std::to_string(points.size()) + " values is not a multiple of dimension " +
                     std::to_string(dimension);
      return result;
   }
   run_qhull(points, dimension, "qhull Q0", result);
   // Input, singular-input and memory errors do not depend on merging; precision, topology and
   // wide-facet errors do.
   if (result.built || result.qhull_code == qh_ERRinput || result.qhull_code == qh_ERRsingular ||
       result.qhull_code == qh_ERRmem)
      return result;
   result.merged = true;
   run_qhull(points, dimension, "qhull", result);  // Qhull's default merging (Qx in 5-d and up)
   return result;
}

} // namespace gaze
