"""The memory bank: SQLite/SQLAlchemy rows (the truth), a FAISS index (a cache), text encoders, import/export."""
