"""Modal dialogs and the one service (``dialogs``) through which the application asks the user.

Tests replace the service's methods to answer without a person.
"""
from .service import RESULT_FILTERS, dialogs

__all__ = ["RESULT_FILTERS", "dialogs"]
