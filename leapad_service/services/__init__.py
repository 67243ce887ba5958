"""HTTP microservices (FastAPI): scene understanding and the two decision processes, and the loop's client
(the ``service`` agent)."""
