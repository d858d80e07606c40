#pragma once
// A long computation (a data set's metrics, a report) on a worker thread: QtConcurrent with a
// QPromise for results and progress, plus a cancel flag for core's loops, which poll a
// std::atomic_bool (QFuture::cancel() alone does not reach them). Each kind of job has a
// one-thread pool of its own, so a long job never holds a thread of the global pool that panels
// queue their short computations on (the metrics panel).

#include <QFuture>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <memory>

namespace aubs {

template <class Result>
class BackgroundJob {
public:
    using CancelFlag = std::shared_ptr<std::atomic_bool>;

    // Runs work(QPromise<Result> &, args..., CancelFlag) on the job kind's thread.
    template <class Work, class... Args>
    static BackgroundJob start(Work work, Args... args)
    {
        static QThreadPool *const pool = [] {
            auto *p = new QThreadPool;  // lives as long as the program: jobs may outlast any owner
            p->setMaxThreadCount(1);
            return p;
        }();
        BackgroundJob job;
        job.m_cancel = std::make_shared<std::atomic_bool>(false);
        job.m_future = QtConcurrent::run(pool, work, std::move(args)..., job.m_cancel);
        return job;
    }

    const QFuture<Result> &future() const { return m_future; }
    void cancel()
    {
        if (m_cancel)
            m_cancel->store(true);
        m_future.cancel();
    }

private:
    QFuture<Result> m_future;
    CancelFlag m_cancel;
};

}  // namespace aubs
