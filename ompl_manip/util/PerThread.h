// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <boost/thread/tss.hpp>
#include <functional>
#include <memory>

namespace ompl_manip
{
    /** \brief One lazily created T per calling thread, owned by this object (no lock on access).
        Used by validity checkers so OMPL's const isValid() can run on several threads. */
    template <typename T>
    class PerThread
    {
    public:
        explicit PerThread(std::function<std::unique_ptr<T>()> make) : make_(std::move(make))
        {
        }
        T &get() const
        {
            T *p = slot_.get();
            if (p == nullptr)
            {
                slot_.reset(make_().release());
                p = slot_.get();
            }
            return *p;
        }

    private:
        std::function<std::unique_ptr<T>()> make_;
        mutable boost::thread_specific_ptr<T> slot_;
    };
}  // namespace ompl_manip
