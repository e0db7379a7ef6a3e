def report_main(args):
    raise NotImplementedError
