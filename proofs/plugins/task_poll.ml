(* task_poll -- loaded into every WP run (-load-module, mk/proof.mk).

   Frama-C 25's command-line task scheduler (Task.on_idle) sleeps 50 ms
   after each scheduling round. A replay from the WP cache turns every prover
   run into a cache lookup that ends within one round, so each goal waited two
   or three rounds for nothing: strace of `-wp-fct measure_speeds` replayed
   offline counted 207 sleeps of 50 ms, 10.4 s of its 25 s wall time.

   This polls every millisecond instead. It changes when results are
   collected, never what is proved: the Why3 tasks, hence the cache keys, are
   the same (the same replay hits the same 86/86 entries), and a real prover
   run only gets its result up to 49 ms sooner. The loop and its exit on
   Db.Cancel are the default ones; only the period differs. *)

let poll_period_s = 0.001

let () =
  Task.on_idle :=
    fun step ->
      try
        while step () do
          Unix.sleepf poll_period_s
        done
      with Db.Cancel -> ()
