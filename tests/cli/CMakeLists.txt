# filled by the CLI work
