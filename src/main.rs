//! The `stickslip` binary: parses the command line and reports errors.

use clap::Parser;

fn main() {
    let cli = stickslip::cli::Cli::parse();
    if let Err(err) = stickslip::cli::run(cli) {
        let code = err.exit_code();
        if code != 0 {
            eprintln!("error: {err}");
        }
        std::process::exit(code);
    }
}
