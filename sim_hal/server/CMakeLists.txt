# dvlc-world server sources (added with the DDS issue).
