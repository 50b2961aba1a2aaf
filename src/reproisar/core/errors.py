"""The error every bad input of the library raises: one line naming the parameter (or file), the value
and what is allowed."""


class ScenarioError(ValueError):
    """A scenario value is invalid; the message names parameter, value and expectation."""
