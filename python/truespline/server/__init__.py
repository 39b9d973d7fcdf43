"""``truespline serve``: the browser editor and its JSON API (``app``)."""
