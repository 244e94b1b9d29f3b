This file is plain text { "robot": "no" }, not XML.
