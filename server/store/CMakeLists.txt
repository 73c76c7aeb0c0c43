# The SQLite job store (filled in by the store work).
