#include "post_order_application.h"

#include <atomic>
#include <thread>

namespace infosearch::test {

namespace {
std::atomic<unsigned long> g_begun{0};
std::atomic<unsigned long> g_posted{0};
}  // namespace

void PostOrderApplication::beginPost() {
  g_begun.fetch_add(1);
}

void PostOrderApplication::endPost() {
  g_posted.fetch_add(1);
}

bool PostOrderApplication::notify(QObject* receiver, QEvent* event) {
  // A post of postAcross() that is in the queue but not counted yet is at most a few instructions from endPost();
  // a thread never delivers events inside its own postAcross(), so this cannot wait on itself.
  while (g_posted.load() < g_begun.load()) std::this_thread::yield();
  return QApplication::notify(receiver, event);
}

}  // namespace infosearch::test
