/* ----------------------------------------------------------------------
   USER-FLUIDBED: the main program of the project's lmp (replaces LAMMPS' src/main.cpp, whose
   LAMMPS_EXCEPTIONS branch calls MPI_Abort on an error->one() without flushing the stdio buffers:
   a run with stdout redirected to a file or a pipe then lost the ERROR line and the last thermo lines,
   on the screen and in log.lammps).

   Differences from LAMMPS' main:
     - stdout is line-buffered on every rank, and the log file once LAMMPS has opened it, so that a
       rank killed by another rank's MPI_Abort loses no complete line;
     - on an error->one() (LAMMPSAbortException) the screen, log and stdout of this rank are flushed
       before MPI_Abort, and the message is also written to stderr when stdout is not a terminal
       (redirected, piped, or a rank under mpirun), so that it is seen wherever the output went;
     - an error->one() on a rank other than 0 (whose log is not log.lammps: only rank 0 writes it) is
       also appended to rank 0's log file, the one of the command line (-log/-l, default log.lammps;
       not with -partition, and not after the input's log command switched files);
     - any other exception (std::bad_alloc, fmt::format_error, ...) is reported as an ERROR line on
       the screen, in the log and on stderr instead of terminating without a word.
   It uses only the LAMMPS API that is stable across versions (the LAMMPS(argc, argv, comm)
   constructor, Input::file(), the exception classes of exceptions.h, the screen/logfile members).
------------------------------------------------------------------------- */

#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "universe.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <unistd.h>

using namespace LAMMPS_NS;

namespace {

LAMMPS *instance = nullptr;
std::string command_line_log = "log.lammps";  // rank 0's log file; empty: none or unknown

// the log file of the command line: -log/-l NAME (none: no log), or log.lammps; unknown with partitions
void find_command_line_log(int argc, char **argv)
{
  for (int i = 1; i < argc; i++) {
    const std::string a = argv[i];
    if ((a == "-log" || a == "-l") && i + 1 < argc) command_line_log = argv[++i];
    if (a == "-partition" || a == "-p") {
      command_line_log.clear();
      return;
    }
  }
  if (command_line_log == "none") command_line_log.clear();
}

// an error on a rank other than 0: append its message to rank 0's log (O_APPEND: whole lines)
void append_to_rank0_log(const std::string &message)
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0 || command_line_log.empty()) return;
  if (FILE *f = fopen(command_line_log.c_str(), "a")) {
    fputs(message.c_str(), f);
    fclose(f);
  }
}

void flush_outputs()
{
  if (instance) {
    if (instance->screen) fflush(instance->screen);
    if (instance->logfile) fflush(instance->logfile);
    if (instance->universe) {
      if (instance->universe->uscreen) fflush(instance->universe->uscreen);
      if (instance->universe->ulogfile) fflush(instance->universe->ulogfile);
    }
  }
  fflush(stdout);
  fflush(stderr);
}

// line-buffer the log file LAMMPS has opened (glibc keeps the buffer and its contents)
void line_buffer_log()
{
  if (instance && instance->logfile) setvbuf(instance->logfile, nullptr, _IOLBF, BUFSIZ);
}

[[noreturn]] void abort_run(const std::string &message, bool already_printed)
{
  if (!already_printed && instance) {
    if (instance->screen) fputs(message.c_str(), instance->screen);
    if (instance->logfile) fputs(message.c_str(), instance->logfile);
  }
  if (already_printed ? !isatty(fileno(stdout)) : true) fputs(message.c_str(), stderr);
  flush_outputs();
  append_to_rank0_log(message);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::exit(1);
}

}    // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  setvbuf(stdout, nullptr, _IOLBF, BUFSIZ);
  find_command_line_log(argc, argv);

  try {
    instance = new LAMMPS(argc, argv, MPI_COMM_WORLD);
    line_buffer_log();
    instance->input->file();
    delete instance;
    instance = nullptr;
  } catch (LAMMPSAbortException &ae) {
    abort_run(ae.what(), true);    // error->one(): printed on this rank's screen and log already
  } catch (LAMMPSException &e) {
    flush_outputs();               // error->all(): every rank got here, rank 0 printed the message
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    std::exit(1);
  } catch (std::bad_alloc &) {
    int me = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    abort_run("ERROR on proc " + std::to_string(me) + ": out of memory (std::bad_alloc)\n", false);
  } catch (std::exception &e) {
    int me = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    abort_run("ERROR on proc " + std::to_string(me) + ": unexpected exception: " + e.what() + "\n", false);
  }
  flush_outputs();
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
