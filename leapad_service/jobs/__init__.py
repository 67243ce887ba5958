"""Background jobs: reflection on a durable queue (huey), with a jobs table the API and dashboard read."""
