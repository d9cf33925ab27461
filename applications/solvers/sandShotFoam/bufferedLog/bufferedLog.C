/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "bufferedLog.H"

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <unistd.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // The one log holding std::cout, for the exit handler
    Foam::bufferedLog* activeLog = nullptr;

    void writeOutAtExit()
    {
        if (activeLog)
        {
            activeLog->writeOut();
        }
    }

    // SIGTERM (mpirun stopping the other ranks when one has failed) and
    // SIGINT: the held log goes straight to the file descriptor, then the
    // handler that was there before (OpenFOAM's, or the default) runs
    struct sigaction termWas, intWas;

    void writeOutOnSignal(int sig)
    {
        if (activeLog)
        {
            activeLog->writeOutRaw(STDOUT_FILENO);
        }
        sigaction(sig, sig == SIGTERM ? &termWas : &intWas, nullptr);
        raise(sig);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bufferedLog::bufferedLog(const double flushInterval)
:
    target_(nullptr),
    cerrTie_(nullptr),
    flushInterval_(flushInterval),
    held_(),
    lastWrite_(std::chrono::steady_clock::now()),
    errorBuffer_(*this),
    errorTie_(&errorBuffer_)
{
    if (flushInterval_ <= 0 || activeLog)
    {
        return;
    }

    held_.reserve(1 << 16);
    std::cout.flush();
    target_ = std::cout.rdbuf(this);
    cerrTie_ = std::cerr.tie(&errorTie_);

    // Pstream::exit and FatalError end the process with exit(): write out
    // first (the handler is registered once; it does nothing once the
    // object has gone)
    static const bool registered = (std::atexit(writeOutAtExit) == 0);
    (void)registered;
    activeLog = this;

    struct sigaction action;
    action.sa_handler = writeOutOnSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    sigaction(SIGTERM, &action, &termWas);
    sigaction(SIGINT, &action, &intWas);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::bufferedLog::~bufferedLog()
{
    if (target_)
    {
        writeOut();
        std::cout.rdbuf(target_);
        std::cerr.tie(cerrTie_);
        activeLog = nullptr;
        sigaction(SIGTERM, &termWas, nullptr);
        sigaction(SIGINT, &intWas, nullptr);
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::bufferedLog::int_type Foam::bufferedLog::overflow(int_type c)
{
    if (!traits_type::eq_int_type(c, traits_type::eof()))
    {
        held_.push_back(traits_type::to_char_type(c));
    }
    return traits_type::not_eof(c);
}


std::streamsize Foam::bufferedLog::xsputn(const char* s, std::streamsize n)
{
    held_.append(s, n);
    return n;
}


int Foam::bufferedLog::sync()
{
    // endl and flush land here: held until the end of the time step
    return 0;
}


int Foam::bufferedLog::flushOnError::sync()
{
    log_.writeOut();
    return 0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::bufferedLog::endStep()
{
    if (!target_)
    {
        return;
    }

    const auto now = std::chrono::steady_clock::now();
    if
    (
        std::chrono::duration<double>(now - lastWrite_).count()
     >= flushInterval_
    )
    {
        writeOut();
        lastWrite_ = now;
    }
}


void Foam::bufferedLog::writeOut()
{
    if (!target_)
    {
        return;
    }

    if (!held_.empty())
    {
        target_->sputn(held_.data(), std::streamsize(held_.size()));
        held_.clear();
    }
    target_->pubsync();
}


void Foam::bufferedLog::writeOutRaw(const int fd) const
{
    // Only async-signal-safe calls: a signal may come mid-step
    const char* data = held_.data();
    std::size_t left = held_.size();
    while (left > 0)
    {
        const ssize_t n = ::write(fd, data, left);
        if (n <= 0)
        {
            break;
        }
        data += n;
        left -= std::size_t(n);
    }
}


// ************************************************************************* //
