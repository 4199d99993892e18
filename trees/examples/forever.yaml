# Never finishes on its own: use with --max-time to see the cap halt it.
trees:
  Main:
    keep_running_until_failure:
      child:
        wait: {seconds: 0.5}
