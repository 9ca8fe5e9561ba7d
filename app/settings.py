"""Service settings: one pydantic-settings class, read from ``RAILDYN_*`` environment variables.

No other module reads the environment; everything receives a :class:`Settings` instance.
"""

from __future__ import annotations

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

MIN_TOKEN_LENGTH = 16
"""Shortest accepted API token (e.g. ``python -c 'import secrets; print(secrets.token_hex())'``)."""
BODY_GRACE_SECONDS = 5.0
"""How far a request body may lag behind ``min_body_rate`` (and the longest wait for its first
chunk), s (app.api.slow_body)."""


class Settings(BaseSettings):
    """Every tunable of the API, the queue and the workers (env var = ``RAILDYN_`` + name)."""

    model_config = SettingsConfigDict(env_prefix="RAILDYN_", extra="ignore")

    database_url: str = Field(
        default="sqlite:///./raildyn.db",
        description="SQLAlchemy URL: sqlite:///path.db or postgresql+psycopg://user@host/db",
    )
    api_token: str | None = Field(
        default=None,
        description="When set, every endpoint except /health needs 'Authorization: Bearer "
                    f"<token>'; at least {MIN_TOKEN_LENGTH} characters (unset = no auth)",
    )
    max_body_bytes: int = Field(
        default=1_000_000, gt=0, description="Largest accepted request body, bytes (413 above)"
    )
    min_body_rate: float = Field(
        default=1_000.0, gt=0,
        description=f"Slowest accepted request body, bytes/s: after a {BODY_GRACE_SECONDS:g} s "
                    "head start a body that falls behind this rate is answered 408 and its "
                    "connection closed",
    )
    max_study_points: int = Field(
        default=20_000, gt=0, description="Largest accepted study, points (422 above)"
    )
    study_chunk_points: int = Field(
        default=500, gt=0, description="Most study points per job (one batched solver call each)"
    )
    job_timeout: float = Field(
        default=600.0, gt=0, description="Wall-clock limit of one job attempt, s"
    )
    max_attempts: int = Field(
        default=3, gt=0, description="Attempts of a job that raises an unexpected error"
    )
    max_deaths: int = Field(
        default=3, gt=0, description="Worker deaths (expired leases) after which a job fails"
    )
    lease_seconds: float = Field(
        default=30.0, gt=0, description="Lease of a claimed job; renewed by heartbeat, s"
    )
    heartbeat_seconds: float = Field(
        default=5.0, gt=0, description="Interval of lease renewal and worker heartbeat, s"
    )
    compute_threads: int = Field(
        default=2, gt=0, description="Threads of the API's synchronous computations "
                                     "(POST /contact, GET /contact/...)")
    compute_queue: int = Field(
        default=8, ge=0, description="Synchronous computations that may wait for a thread; "
                                     "more are answered 503 with Retry-After")
    poll_seconds: float = Field(
        default=0.2, gt=0, description="Idle worker's wait between claim attempts on SQLite, s"
    )
    idle_poll_seconds: float = Field(
        default=30.0, gt=0,
        description="PostgreSQL: an idle worker's longest wait between claim attempts, s "
                    "(it is woken at once by LISTEN/NOTIFY; this poll finds the expired "
                    "leases of dead workers)",
    )
    study_chunk_seconds: float = Field(
        default=10.0, gt=0,
        description="Target wall time of one study chunk, s (its points = this over the "
                    "measured cost per point, at most study_chunk_points)",
    )

    @field_validator("api_token")
    @classmethod
    def _token_long_enough(cls, token: str | None) -> str | None:
        """An empty or short token is a mistake, not a way to turn authentication off."""
        if token is not None and len(token.strip()) < MIN_TOKEN_LENGTH:
            raise ValueError(f"must have at least {MIN_TOKEN_LENGTH} "
                             "characters (leave it unset to run without authentication)")
        return token
