//! `glide`: solves Gliding Motion Designer scene files (`glide-scene/1`) from the command line.
//!
//! Exit status: 0 solved, 2 bad input (the message names the field), 3 a numeric failure,
//! 1 an I/O error.

use clap::{Parser, Subcommand};
use glide_solver::examples::{example, EXAMPLE_NAMES};
use glide_solver::scene::parse_scene;
use glide_solver::{solve, SolveError};
use std::io::Read;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "glide", version, about = "Solve gliding-motion, motion and surface-curve scenes")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate and solve SCENE (a file, or `-` for standard input); print the result JSON.
    Solve {
        scene: String,
        /// Indent the result JSON.
        #[arg(long)]
        pretty: bool,
        /// Write the result to this file instead of standard output.
        #[arg(short, long)]
        output: Option<String>,
    },
    /// Validate SCENE without solving it; print `ok` or the error.
    Validate { scene: String },
    /// Print the example scene NAME (after the paper's figures); without NAME, list them.
    Example { name: Option<String> },
}

fn read_input(path: &str) -> Result<String, String> {
    if path == "-" {
        let mut s = String::new();
        std::io::stdin().read_to_string(&mut s).map_err(|e| format!("cannot read standard input: {e}"))?;
        Ok(s)
    } else {
        std::fs::read_to_string(path).map_err(|e| format!("cannot read {path}: {e}"))
    }
}

fn fail(code: u8, msg: &str) -> ExitCode {
    eprintln!("glide: {msg}");
    ExitCode::from(code)
}

fn run_solve(path: &str, pretty: bool, output: Option<&str>) -> ExitCode {
    let text = match read_input(path) {
        Ok(t) => t,
        Err(e) => return fail(1, &e),
    };
    let scene = match parse_scene(&text) {
        Ok(s) => s,
        Err(e) => return fail(2, &format!("invalid scene: {e}")),
    };
    let result = match solve(&scene) {
        Ok(r) => r,
        Err(SolveError::Input(e)) => return fail(2, &format!("invalid scene: {e}")),
        Err(e @ SolveError::Numeric(_)) => return fail(3, &e.to_string()),
    };
    for note in &result.stats.notes {
        eprintln!("glide: note: {note}");
    }
    let json = if pretty {
        serde_json::to_string_pretty(&result).expect("results hold only finite numbers")
    } else {
        result.to_json()
    };
    match output {
        Some(file) => {
            if let Err(e) = std::fs::write(file, json + "\n") {
                return fail(1, &format!("cannot write {file}: {e}"));
            }
        }
        None => println!("{json}"),
    }
    ExitCode::SUCCESS
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Solve { scene, pretty, output } => run_solve(&scene, pretty, output.as_deref()),
        Command::Example { name: None } => {
            println!("{}", EXAMPLE_NAMES.join("\n"));
            ExitCode::SUCCESS
        }
        Command::Example { name: Some(name) } => match example(&name) {
            Some(scene) => {
                println!("{}", serde_json::to_string_pretty(&scene).expect("examples are plain JSON"));
                ExitCode::SUCCESS
            }
            None => fail(2, &format!("no example named `{name}` (try: {})", EXAMPLE_NAMES.join(", "))),
        },
        Command::Validate { scene } => match read_input(&scene).map(|t| parse_scene(&t)) {
            Err(e) => fail(1, &e),
            Ok(Err(e)) => fail(2, &format!("invalid scene: {e}")),
            Ok(Ok(s)) => {
                for w in &s.warnings {
                    eprintln!("glide: note: {w}");
                }
                println!("ok");
                ExitCode::SUCCESS
            }
        },
    }
}
