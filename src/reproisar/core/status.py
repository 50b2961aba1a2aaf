"""Run statuses and the exit codes of the command line (one meaning each).

============================  ====  ==========================================================
status                        exit  meaning
============================  ====  ==========================================================
``converged``                 0     a solution, verified against the original C1–C9
``iteration_cap``             0     a verified solution; the AO stopped at ``max_iter``
``infeasible``                1     no solution exists: a closed-form certificate says why
``no_feasible_start``         1     no feasible start was found (heuristic and phase I); the
                                    best violation reached is recorded; it may still be feasible
(bad input)                   2     a parameter, option or file was rejected before any solve
``solver_failure``            3     (P8) never reached status optimal; or an unexpected error
``violates_constraints``      3     diagnostic runs only (``enforce_feasibility=False``)
============================  ====  ==========================================================
"""

SOLVED = ("converged", "iteration_cap")
NO_SOLUTION = ("infeasible", "no_feasible_start")

EXIT_OK, EXIT_NO_SOLUTION, EXIT_BAD_INPUT, EXIT_FAILURE = 0, 1, 2, 3


def exit_code(status: str) -> int:
    """The command-line exit code of a run that ended with ``status`` (see the module table).

    Parameters
    ----------
    status : str
        A run status (``reproisar.core.status``) [-].

    Returns
    -------
    int
        The exit code [1].
    """
    if status in SOLVED:
        return EXIT_OK
    if status in NO_SOLUTION:
        return EXIT_NO_SOLUTION
    return EXIT_FAILURE
