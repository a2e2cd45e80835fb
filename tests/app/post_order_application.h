// Makes the ordering Qt's event queue gives visible to ThreadSanitizer, for a test that posts to a worker thread.
//
// Posting an event (a queued call) and delivering it synchronise through the receiving thread's post-event QMutex,
// which Debian's Qt (not built with -fsanitize=thread) implements with a futex TSan cannot see, so every argument
// handed over looks like a race. A post made through postAcross() bumps an atomic count after it is queued, and
// this application, before delivering any event on any thread, waits until every post begun has been counted and
// reads the count: a release/acquire pair in our own (instrumented) code that states exactly the edge Qt's mutex
// gives — everything the posting thread did up to the post happens before the delivery — and nothing more. Plain
// C++ atomics, so the same in every build.
#pragma once

#include <QApplication>

#include <atomic>
#include <thread>
#include <utility>

namespace infosearch::test {

class PostOrderApplication : public QApplication {
public:
  using QApplication::QApplication;

  bool notify(QObject* receiver, QEvent* event) override {
    // A post of postAcross() that is in the queue but not counted yet is at most a few instructions from endPost();
    // a thread never delivers events inside its own postAcross(), so this cannot wait on itself.
    while (s_posted.load() < s_begun.load()) std::this_thread::yield();
    return QApplication::notify(receiver, event);
  }

  static void beginPost() { s_begun.fetch_add(1); }
  static void endPost() { s_posted.fetch_add(1); }

private:
  static inline std::atomic<unsigned long> s_begun{0};
  static inline std::atomic<unsigned long> s_posted{0};
};

// Runs `post` (a queued invokeMethod, or a thread-safe member that posts, such as LearningWorker::requestSnapshot)
// so that what this thread did up to it happens before the delivery, for TSan.
template <typename Post>
void postAcross(Post&& post) {
  PostOrderApplication::beginPost();
  std::forward<Post>(post)();
  PostOrderApplication::endPost();
}

}  // namespace infosearch::test
