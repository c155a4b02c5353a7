# db: filled in by its issue.
