# only a comment, no document

