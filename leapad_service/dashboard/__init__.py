"""The admin dashboard: server-rendered pages over the API's bank, runs and jobs (no CDN, assets local)."""
